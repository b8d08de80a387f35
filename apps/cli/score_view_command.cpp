#include "score_view_command.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/parse.h"
#include "exit_codes.h"
#include "scenario/load.h"
#include "sim/scoring.h"

namespace si::cli {
namespace {

struct ScoreViewArgs {
  std::string scenario = kDefaultScenario;
  std::string caric_dir;
  std::string pose;
  std::string gimbal;
  std::string velocity = "0,0,0";
  std::string rates = "0,0,0";
  std::string gimbal_rates = "0,0";
  bool json = false;
};

// "1,2,3" -> exactly `count` finite numbers, or an error naming the flag.
Expected<std::vector<double>> Numbers(const std::string& flag, const std::string& text, std::size_t count,
                                      const char* meaning) {
  const auto values = ParseNumberList(text);
  if (!values || values->size() != count) {
    return Error{flag + " '" + text + "': expected " + std::to_string(count) + " comma-separated finite numbers (" +
                 meaning + ")"};
  }
  return *values;
}

int ScoreView(const ScoreViewArgs& args) {
  auto pose = Numbers("--pose", args.pose, 4, "x,y,z in m and yaw in degrees");
  if (!pose) return Fail(pose.error().message);
  auto gimbal = Numbers("--gimbal", args.gimbal, 2, "pitch,yaw in degrees relative to the body");
  if (!gimbal) return Fail(gimbal.error().message);
  auto velocity = Numbers("--velocity", args.velocity, 3, "vx,vy,vz in m/s, world frame");
  if (!velocity) return Fail(velocity.error().message);
  auto rates = Numbers("--rates", args.rates, 3, "body angular velocity wx,wy,wz in deg/s, world frame");
  if (!rates) return Fail(rates.error().message);
  auto gimbal_rates = Numbers("--gimbal-rates", args.gimbal_rates, 2, "gimbal pitch,yaw rates in deg/s");
  if (!gimbal_rates) return Fail(gimbal_rates.error().message);

  std::optional<std::filesystem::path> caric;
  if (!args.caric_dir.empty()) caric = std::filesystem::path(args.caric_dir);
  auto scenario = LoadScenario(args.scenario, caric);
  if (!scenario) return Fail(scenario.error().message);

  sim::VehicleState vehicle;  // level body: roll = pitch = 0
  vehicle.position_m = Vec3((*pose)[0], (*pose)[1], (*pose)[2]);
  vehicle.yaw_rad = DegToRad((*pose)[3]);
  vehicle.velocity_mps = Vec3((*velocity)[0], (*velocity)[1], (*velocity)[2]);
  vehicle.angular_velocity_W_rps = Vec3(DegToRad((*rates)[0]), DegToRad((*rates)[1]), DegToRad((*rates)[2]));
  sim::GimbalState g;
  g.pitch_rad = DegToRad((*gimbal)[0]);
  g.yaw_rad = DegToRad((*gimbal)[1]);
  g.pitch_rate_rps = DegToRad((*gimbal_rates)[0]);
  g.yaw_rate_rps = DegToRad((*gimbal_rates)[1]);

  const RayCaster caster((*scenario)->mesh());
  const sim::CaptureScorer scorer(**scenario, caster);
  std::vector<sim::PointScore> scores;
  scorer.Score(sim::ComputeCameraPose(vehicle, g, (*scenario)->spec().camera), scores);
  double total = 0.0;
  for (const auto& s : scores) total += s.score;

  if (args.json) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& s : scores) {
      points.push_back({{"id", s.index}, {"q_blur", s.q_blur}, {"q_res", s.q_res}, {"score", s.score}});
    }
    std::cout << nlohmann::json{{"total", total}, {"points", points}}.dump() << "\n";
  } else {
    std::cout << fmt::format("{} points score >= {} from this capture, total {:.3f}\n", scores.size(),
                             sim::kMinCaptureScore, total);
    std::cout << fmt::format("  {:>6} {:>7} {:>7} {:>7}\n", "id", "q_blur", "q_res", "score");
    for (const auto& s : scores) {
      std::cout << fmt::format("  {:>6} {:>7.3f} {:>7.3f} {:>7.3f}\n", s.index, s.q_blur, s.q_res, s.score);
    }
  }
  return kExitOk;
}

}  // namespace

void AddScoreViewCommand(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<ScoreViewArgs>();
  CLI::App* cmd = app.add_subcommand("score-view", "what one capture from a given state would score");
  cmd->add_option("--scenario", args->scenario, "built-in name, CARIC name with --caric, or a scenario YAML file")
      ->capture_default_str();
  cmd->add_option("--caric", args->caric_dir, "a caric_mission checkout")->check(CLI::ExistingDirectory);
  cmd->add_option("--pose", args->pose, "x,y,z,yaw_deg of the body centre (level body)")->required();
  cmd->add_option("--gimbal", args->gimbal, "pitch_deg,yaw_deg relative to the body (positive pitch looks down)")
      ->required();
  cmd->add_option("--velocity", args->velocity, "vx,vy,vz in m/s (world frame)")->capture_default_str();
  cmd->add_option("--rates", args->rates, "body angular velocity wx,wy,wz in deg/s (world frame)")
      ->capture_default_str();
  cmd->add_option("--gimbal-rates", args->gimbal_rates, "gimbal pitch,yaw rates in deg/s")->capture_default_str();
  cmd->add_flag("--json", args->json, "print {\"total\", \"points\": [{id, q_blur, q_res, score}]}");
  cmd->callback([&action, args] { action = [args] { return ScoreView(*args); }; });
}

}  // namespace si::cli
