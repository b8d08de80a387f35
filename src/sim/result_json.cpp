#include "sim/result_json.h"

#include <nlohmann/json.hpp>
#include <sstream>

namespace si::sim {
namespace {

nlohmann::json Vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

std::string ResultToJson(const MissionResult& r, const std::string& config_json, bool include_wall_time) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["strategy"] = r.strategy;
  j["fleet"] = r.fleet;
  j["seed"] = r.seed;
  j["comm_mode"] = r.comm_mode;
  j["time_limit_s"] = r.time_limit_s;
  j["mission_start_s"] = r.mission_start_s;
  j["score"] = r.score;
  j["max_score"] = r.max_score;
  j["points_detected"] = r.points_detected;
  nlohmann::json collisions = nlohmann::json::array();
  for (const auto& c : r.collisions) {
    collisions.push_back(
        {{"time_s", c.time_s}, {"vehicle", c.vehicle}, {"other", c.other}, {"position_m", Vec(c.position_m)}});
  }
  j["collisions"] = collisions;
  nlohmann::json faults = nlohmann::json::array();
  for (const auto& f : r.faults) faults.push_back({{"time_s", f.time_s}, {"what", f.what}});
  j["faults"] = faults;
  nlohmann::json errors = nlohmann::json::array();
  for (const auto& e : r.planner_errors) errors.push_back({{"time_s", e.time_s}, {"node", e.node}, {"what", e.what}});
  j["planner_errors"] = errors;
  j["min_separation_m"] = r.min_separation_m;
  j["vehicles_alive"] = r.vehicles_alive;
  j["comm_bytes"] = r.comm_bytes;
  nlohmann::json vehicles = nlohmann::json::array();
  for (const auto& v : r.vehicles) {
    vehicles.push_back({{"name", v.name},
                        {"role", v.role},
                        {"alive", v.alive},
                        {"distance_m", v.distance_m},
                        {"comm_bytes_sent", v.comm_bytes_sent},
                        {"messages_sent", v.messages_sent},
                        {"rejected_setpoints", v.rejected_setpoints},
                        {"planner_error", v.planner_error},
                        {"final_position_m", Vec(v.final_position_m)},
                        {"ended_home", v.ended_home},
                        {"final_speed_mps", v.final_speed_mps},
                        {"ended_still", v.ended_still},
                        {"min_structure_distance_m", v.min_structure_distance_m},
                        {"best_record_sum", v.best_record_sum},
                        {"boxes_entered", v.boxes_entered},
                        {"killed_by_fault", v.killed_by_fault},
                        {"max_climb_m", v.max_climb_m},
                        {"max_departure_m", v.max_departure_m},
                        {"never_left_spawn", v.never_left_spawn()}});
  }
  j["vehicles"] = vehicles;
  j["warnings"] = r.warnings;
  nlohmann::json timeline = nlohmann::json::array();
  for (const auto& [t, s] : r.timeline) timeline.push_back({t, s});
  j["timeline"] = timeline;
  if (include_wall_time) {
    j["wall_time_s"] = r.wall_time_s;
    j["real_time_factor"] = r.real_time_factor;
    const auto& p = r.profile;
    j["profile"] = {{"lidar_s", p.lidar_s},
                    {"depth_s", p.depth_s},
                    {"depth_rays", p.depth_rays},
                    {"capture_s", p.capture_s},
                    {"topology_s", p.topology_s},
                    {"collision_s", p.collision_s},
                    {"planner_s", p.planner_s},
                    {"rest_s", p.rest_s},
                    {"lidar_rays", p.lidar_rays},
                    {"capture_rays", p.capture_rays},
                    {"topology_rays", p.topology_rays},
                    {"planner_ticks", p.planner_ticks},
                    {"planner_tick_median_ms", p.planner_tick_median_ms},
                    {"planner_tick_p99_ms", p.planner_tick_p99_ms},
                    {"planner_tick_max_ms", p.planner_tick_max_ms}};
  }
  if (!config_json.empty()) j["config"] = nlohmann::json::parse(config_json);
  return j.dump(2);
}

std::string TimelineCsv(const MissionResult& result) {
  std::ostringstream out;
  out.precision(17);
  out << "time_s,score\n";
  for (const auto& [t, s] : result.timeline) out << t << "," << s << "\n";
  return out.str();
}

}  // namespace si::sim
