#include "ros_command.h"

#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "bridge/caric_bridge.h"
#include "exit_codes.h"
#include "mission_options.h"
#include "mission_outputs.h"
#include "scenario/load.h"
#include "sim/fleet.h"
#include "sim/replay.h"
#include "sim/result_json.h"
#ifdef SI_HAVE_ROS
#include "ros/ros_node.h"
#endif

namespace si::cli {
namespace {

struct RosArgs {
  std::string scenario = kDefaultScenario;
  std::string caric_dir;
  std::string fleet;
  double time_limit_s = 0.0;
  double rate = 1.0;
  double startup_wait_s = 10.0;
  std::string out_dir;
  bool quiet = false;
};

#ifdef SI_HAVE_ROS
std::string ConfigJson(const RosArgs& args, const Scenario& scenario, const sim::MissionConfig& config) {
  nlohmann::json j;
  j["scenario"] = scenario.name();
  j["scenario_source"] = scenario.spec().source;
  j["strategy"] = "ros";
  j["fleet"] = args.fleet;
  j["time_limit_s"] = config.time_limit_s > 0 ? config.time_limit_s : scenario.time_limit_s();
  j["comm_mode"] = sim::CommModeName(config.comm_mode);
  j["rate"] = args.rate;
  j["r_des_mm_per_px"] = scenario.r_des_mm_per_px();
  j["interest_points"] = scenario.interest_points().size();
  return j.dump();
}

// What the bridge could not honour, per vehicle, and what ppcom relayed.
void PrintBridgeReport(const bridge::CaricBridge& bridge, const rosnode::ServeStats& stats, double target_rate) {
  const std::string target = target_rate > 0 ? fmt::format("{:g}x", target_rate) : std::string("as fast as it steps");
  std::cout << fmt::format("bridge   {:.2f}x real time (target {}), {} of {} ticks late by > 0.1 s\n",
                           stats.achieved_rate, target, stats.late_ticks, stats.ticks);
  std::cout << fmt::format("  {:<14} {:>12} {:>8} {:>9} {:>10} {:>6} {:>22}\n", "vehicle", "trajectories", "gimbal",
                           "rejected", "superseded", "floods", "ticks without command");
  for (std::size_t i = 0; i < bridge.vehicle_count(); ++i) {
    const bridge::CommandCounters& c = bridge.counters(i);
    const double share = c.ticks_commanded > 0 ? 100.0 * static_cast<double>(c.ticks_without_command) /
                                                     static_cast<double>(c.ticks_commanded)
                                               : 0.0;
    std::cout << fmt::format("  {:<14} {:>12} {:>8} {:>9} {:>10} {:>6} {:>15} ({:.1f}%)\n", bridge.node_names()[i + 1],
                             c.trajectories, c.gimbal_commands, c.rejected, c.superseded, c.flood_ticks,
                             c.ticks_without_command, share);
  }
  for (std::size_t i = 0; i < bridge.vehicle_count(); ++i) {
    const bridge::CommandCounters& c = bridge.counters(i);
    if (!c.lost_at_s) continue;
    if (c.command_age_at_loss_s) {
      std::cout << fmt::format("  {} lost at {:.2f} s, {:.3f} s after its node's last setpoint ({})\n",
                               bridge.node_names()[i + 1], *c.lost_at_s, *c.command_age_at_loss_s, c.command_at_loss);
    } else {
      std::cout << fmt::format("  {} lost at {:.2f} s, never commanded by its node\n", bridge.node_names()[i + 1],
                               *c.lost_at_s);
    }
  }
  const double dropped_share =
      stats.relayed > 0 ? 100.0 * static_cast<double>(stats.relays_dropped) / static_cast<double>(stats.relayed) : 0.0;
  std::cout << fmt::format(
      "ppcom    {} relayed, {} dropped by a relay's queue of 1 ({:.1f}%: replaced by a newer message to the same "
      "target within a tick), {} from nodes that registered no topic\n",
      stats.relayed, stats.relays_dropped, dropped_share, stats.unrouted);
  for (const std::string& r : stats.registrations) std::cout << "  registered: " << r << "\n";
  for (const auto& [from, n] : stats.relayed_from) std::cout << fmt::format("  from {}: {}\n", from, n);
  for (const auto& [to, n] : stats.relayed_to) {
    const auto dropped = stats.dropped_to.find(to);
    std::cout << fmt::format("  to {}: {}, dropped {}\n", to, n,
                             dropped == stats.dropped_to.end() ? 0 : dropped->second);
  }
  if (stats.stopped_by_signal) std::cout << "  stopped by a signal before the time limit\n";
}
#endif

int RunRos(const RosArgs& args) {
#ifndef SI_HAVE_ROS
  (void)args;
  return Fail(
      "this swarm-inspect was built without ROS; install it with scripts/install-ros-deps.sh and build with "
      "make ros (cmake -DSI_ROS=ON)");
#else
  std::optional<std::filesystem::path> caric;
  if (!args.caric_dir.empty()) caric = std::filesystem::path(args.caric_dir);
  auto scenario = LoadScenario(args.scenario, caric);
  if (!scenario) return Fail(scenario.error().message);
  sim::MissionConfig config;
  config.strategy = "ros";
  config.time_limit_s = args.time_limit_s;
  if (!args.fleet.empty()) {
    auto fleet = sim::ParseFleet(args.fleet);
    if (!fleet) return Fail("--fleet: " + fleet.error().message);
    config.fleet = *fleet;
  }
  // Before any file is written: a missing master leaves no half-made mission folder behind.
  if (std::string error; !rosnode::MasterReachable(error)) return Fail(error);
  const std::string config_json = ConfigJson(args, **scenario, config);
  const std::filesystem::path out(args.out_dir);
  auto opened = OpenMissionFolder(args.out_dir, config_json, **scenario);
  if (!opened) return Fail(opened.error().message);
  std::unique_ptr<sim::ReplayWriter> replay = std::move(*opened);
  Progress progress(!args.quiet);
  auto bridge = bridge::CaricBridge::Make(**scenario, config, replay.get(),
                                          [&](double t, double limit, double score) { progress(t, limit, score); });
  if (!bridge) return Fail(bridge.error().message);
  rosnode::ServeOptions options;
  options.rate = args.rate;
  options.startup_wait_s = args.startup_wait_s;
  std::unique_ptr<rosnode::BridgePort> port = rosnode::MakeBridgePort(**bridge);
  rosnode::ServeStats stats;
  std::string error;
  const bool served = rosnode::Serve(*port, options, stats, error);
  progress.Done();
  if (!served) return Fail(error);
  sim::MissionResult result = (*bridge)->Result(stats.wall_s);
  if (stats.stopped_by_signal)
    result.warnings.push_back(fmt::format("stopped by a signal at {:.1f} s", (*bridge)->time_s()));
  const std::string json = sim::ResultToJson(result, config_json);
  if (replay) {
    if (auto s = WriteMissionFiles(out, result, json, *replay, "ros"); !s) return Fail(s.error().message);
  }
  PrintSummary(result, (*scenario)->boxes().size());
  PrintBridgeReport(**bridge, stats, args.rate);
  if (!args.out_dir.empty())
    std::cout << "wrote " << (out / "result.json").string() << ", timeline.csv, mission.replay, report.html\n";
  return kExitOk;
#endif
}

}  // namespace

void AddRosCommand(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<RosArgs>();
  CLI::App* ros = app.add_subcommand("ros", "serve CARIC's ROS 1 interface: participants' nodes fly in our simulator");
  AddScenarioOptions(ros, args->scenario, args->caric_dir, args->fleet);
  AddTimeLimitOption(ros, args->time_limit_s);
  ros->add_option("--rate", args->rate, "target real-time factor (0: as fast as the bridge steps)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  ros->add_option("--startup-wait", args->startup_wait_s,
                  "wall seconds to wait for the nodes before the first tick (the clock stays at 0)")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  ros->add_option("--out", args->out_dir, "write result.json, timeline.csv, mission.replay and report.html here");
  ros->add_flag("--quiet", args->quiet, "no progress bar");
  ros->callback([&action, args] { action = [args] { return RunRos(*args); }; });
}

}  // namespace si::cli
