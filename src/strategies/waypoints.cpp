#include "strategies/waypoints.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/strict_yaml.h"

namespace si::strategies {
namespace {

constexpr double kLoopSampleSpacing_m = 10.0;  // intermediate waypoints along each side of a loop
constexpr double kHomeHeight_m = 3.0;

std::vector<Waypoint> ReadWaypointList(StrictYamlMap& parent, const YAML::Node& list, const std::string& key) {
  std::vector<Waypoint> waypoints;
  ForEachYamlItem(parent, list, key, [&](StrictYamlMap& item, std::size_t) {
    Waypoint w;
    w.position_m = item.Vector("position_m", true, Vec3::Zero());
    w.yaw_rad = DegToRad(item.Number("yaw_deg", false, 0.0));
    w.gimbal_pitch_rad = DegToRad(item.Number("gimbal_pitch_deg", false, 0.0));
    w.gimbal_yaw_rad = DegToRad(item.Number("gimbal_yaw_deg", false, 0.0));
    w.hold_s = item.Number("hold_s", false, 0.0);
    if (w.hold_s < 0) throw item.Fail(item.Required("hold_s"), "key '" + item.Join("hold_s") + "': must be >= 0");
    waypoints.push_back(w);
  });
  return waypoints;
}

// The boxes' common footprint in xy (axis-aligned), their top, grown by the stand-off.
struct Footprint {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  double top_m = 0.0;
};

Footprint FootprintOf(const std::vector<OrientedBox>& boxes, double standoff_m) {
  Footprint f;
  for (const auto& box : boxes) {
    for (const Vec3& c : box.Corners()) {
      f.min = f.min.cwiseMin(c.head<2>());
      f.max = f.max.cwiseMax(c.head<2>());
      f.top_m = std::max(f.top_m, c.z());
    }
  }
  f.min -= Eigen::Vector2d::Constant(standoff_m);
  f.max += Eigen::Vector2d::Constant(standoff_m);
  return f;
}

// The rectangle's corners counter-clockwise, starting with the one after `start` along the loop.
std::vector<Eigen::Vector2d> LoopFrom(const Footprint& f, const Eigen::Vector2d& start) {
  const std::vector<Eigen::Vector2d> corners = {
      {f.min.x(), f.min.y()}, {f.max.x(), f.min.y()}, {f.max.x(), f.max.y()}, {f.min.x(), f.max.y()}};
  // The side that `start` lies on: the corner that ends it comes first.
  std::size_t side = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d a = corners[i];
    const Eigen::Vector2d b = corners[(i + 1) % 4];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((start - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double d = (a + t * ab - start).norm();
    if (d < best) {
      best = d;
      side = i;
    }
  }
  std::vector<Eigen::Vector2d> loop;
  Eigen::Vector2d from = start;
  for (std::size_t k = 1; k <= 4; ++k) {
    const Eigen::Vector2d to = corners[(side + k) % 4];
    const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / kLoopSampleSpacing_m)));
    for (int s = 1; s <= steps; ++s) loop.push_back(from + (to - from) * (static_cast<double>(s) / steps));
    from = to;
  }
  const int steps = std::max(1, static_cast<int>(std::ceil((start - from).norm() / kLoopSampleSpacing_m)));
  for (int s = 1; s <= steps; ++s) loop.push_back(from + (start - from) * (static_cast<double>(s) / steps));
  return loop;
}

Eigen::Vector2d ClosestOnRectangle(const Footprint& f, const Eigen::Vector2d& p) {
  Eigen::Vector2d q = p.cwiseMax(f.min).cwiseMin(f.max);
  if (q != p) return q;  // outside: the clamp is on the boundary
  // Inside: move to the nearest side.
  const double dx0 = p.x() - f.min.x();
  const double dx1 = f.max.x() - p.x();
  const double dy0 = p.y() - f.min.y();
  const double dy1 = f.max.y() - p.y();
  const double m = std::min({dx0, dx1, dy0, dy1});
  if (m == dx0) return {f.min.x(), p.y()};
  if (m == dx1) return {f.max.x(), p.y()};
  if (m == dy0) return {p.x(), f.min.y()};
  return {p.x(), f.max.y()};
}

}  // namespace

namespace {

WaypointPlan ReadWaypointPlan(const YAML::Node& root, const std::string& file) {
  StrictYamlMap top(root, file, "");
  WaypointPlan plan;
  plan.cruise_speed_mps = top.Number("cruise_speed_mps", false, plan.cruise_speed_mps);
  if (!(plan.cruise_speed_mps > 0)) {
    throw top.Fail(top.Required("cruise_speed_mps"), "key 'cruise_speed_mps': must be > 0");
  }
  StrictYamlMap vehicles(top.Required("vehicles"), file, "vehicles");
  for (const auto& entry : vehicles.node()) {
    const std::string name = entry.first.Scalar();
    plan.vehicles[name] = ReadWaypointList(vehicles, vehicles.Required(name), name);
  }
  vehicles.Finish();
  top.Finish();
  return plan;
}

}  // namespace

Expected<WaypointPlan> LoadWaypointPlan(const std::filesystem::path& path) {
  return Capture([&] {
    const std::string file = path.string();
    return ReadWaypointPlan(LoadYamlFile(file), file);
  });
}

Expected<WaypointPlan> ParseWaypointPlan(const std::string& yaml_text, const std::string& file_name) {
  return Capture([&] { return ReadWaypointPlan(ParseYamlText(yaml_text, file_name), file_name); });
}

WaypointsPlanner::WaypointsPlanner(const WaypointsConfig& config, const std::vector<Waypoint>* script)
    : config_(config), scripted_(script != nullptr) {
  if (script != nullptr) plan_ = *script;
}

std::vector<Waypoint> WaypointsPlanner::PlanFromBoxes(const std::vector<OrientedBox>& boxes, std::size_t index,
                                                      std::size_t count, const Vec3& spawn_m,
                                                      const WaypointsConfig& config) {
  std::vector<Waypoint> plan;
  if (boxes.empty() || count == 0) return plan;
  const Footprint f = FootprintOf(boxes, config.standoff_m);
  std::vector<double> layers;
  for (double z = config.min_height_m; z <= f.top_m + config.layer_step_m * 0.5; z += config.layer_step_m) {
    layers.push_back(z);
  }
  // The entry: the point of the loop rectangle nearest to the spawn. The straight leg to it stays
  // outside the footprint (the projection of an outside point onto a convex set).
  const Eigen::Vector2d entry = ClosestOnRectangle(f, spawn_m.head<2>());
  const std::vector<Eigen::Vector2d> loop = LoopFrom(f, entry);
  // Vehicle k flies layers k, k + count, ...: the bands interleave so that every vehicle has work.
  for (std::size_t layer = index; layer < layers.size(); layer += count) {
    const double z = layers[layer];
    if (plan.empty()) plan.push_back(Waypoint{Vec3(spawn_m.x(), spawn_m.y(), z), 0.0, 0.0, 0.0, 0.0});
    plan.push_back(Waypoint{Vec3(entry.x(), entry.y(), z), 0.0, 0.0, kPi / 2, 0.0});
    Eigen::Vector2d previous = entry;
    for (const auto& q : loop) {
      Waypoint w;
      w.position_m = Vec3(q.x(), q.y(), z);
      const Eigen::Vector2d d = q - previous;
      w.yaw_rad = d.norm() > 1e-9 ? std::atan2(d.y(), d.x()) : 0.0;
      w.gimbal_yaw_rad = kPi / 2;  // counter-clockwise loop: the structure is on the left
      plan.push_back(w);
      previous = q;
    }
  }
  return plan;
}

sim::PlannerOutput WaypointsPlanner::Tick(const sim::Observation& obs) {
  const Vec3 p = obs.state.position_m;
  if (!planned_) {
    planned_ = true;
    if (!scripted_ && obs.boxes != nullptr && obs.roster != nullptr) {
      std::size_t index = 0;
      std::size_t count = 0;
      for (const auto& entry : *obs.roster) {
        if (entry.role == sim::NodeRole::kGcs) continue;
        if (entry.name == obs.name) index = count;
        ++count;
      }
      plan_ = PlanFromBoxes(*obs.boxes, index, count, p, config_);
    }
    if (!scripted_ && !plan_.empty()) {
      // Back home at the end: in line of sight of the GCS, so that the captures are uploaded.
      plan_.push_back(Waypoint{Vec3(p.x(), p.y(), plan_.back().position_m.z()), 0.0, 0.0, 0.0, 0.0});
    }
    // A script ends where it ends; no plan at all (or the box plan's end) is a hover above the spawn.
    if (!scripted_ || plan_.empty())
      plan_.push_back(Waypoint{p + Vec3(0, 0, kHomeHeight_m), obs.state.yaw_rad, 0.0, 0.0, 0.0});
  }

  sim::PlannerOutput out;
  sim::Setpoint setpoint;
  sim::GimbalCommand gimbal;
  if (next_ >= plan_.size()) {
    const Waypoint& last = plan_.back();
    out.setpoint = sim::Setpoint::HoldAt(last.position_m, last.yaw_rad);
    out.gimbal = gimbal;
    out.status = "hold at the last waypoint";
    return out;
  }
  const Waypoint& target = plan_[next_];
  out.status = "to waypoint " + std::to_string(next_ + 1) + "/" + std::to_string(plan_.size());
  const Vec3 to = target.position_m - p;
  const double distance = to.norm();
  if (distance > config_.velocity_mode_beyond_m) {
    setpoint.velocity_mps = to / distance * config_.cruise_speed_mps;  // position term off
  } else {
    setpoint.position_m = target.position_m;
  }
  setpoint.yaw_rad = target.yaw_rad;
  gimbal.pitch = target.gimbal_pitch_rad;
  gimbal.yaw = target.gimbal_yaw_rad;
  if (distance <= config_.arrive_radius_m) {
    if (hold_until_s_ < 0) hold_until_s_ = obs.time_s + target.hold_s;
    if (obs.time_s >= hold_until_s_) {
      ++next_;
      hold_until_s_ = -1.0;
    }
  }
  out.setpoint = setpoint;
  out.gimbal = gimbal;
  return out;
}

Expected<sim::PlannerFactory> MakeWaypointsFactory(const std::optional<std::filesystem::path>& plan_file) {
  std::shared_ptr<const WaypointPlan> plan;
  if (plan_file) {
    auto loaded = LoadWaypointPlan(*plan_file);
    if (!loaded) return loaded.error();
    plan = std::make_shared<const WaypointPlan>(std::move(*loaded));
  }
  return sim::PlannerFactory([plan](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<sim::IdlePlanner>());
    WaypointsConfig config;
    if (!plan) return std::unique_ptr<sim::Planner>(std::make_unique<WaypointsPlanner>(config, nullptr));
    config.cruise_speed_mps = plan->cruise_speed_mps;
    const auto it = plan->vehicles.find(node.name);
    static const std::vector<Waypoint> kNone;
    return std::unique_ptr<sim::Planner>(
        std::make_unique<WaypointsPlanner>(config, it == plan->vehicles.end() ? &kNone : &it->second));
  });
}

}  // namespace si::strategies
