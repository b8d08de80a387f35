#include "run_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/file.h"
#include "exit_codes.h"
#include "mission_options.h"
#include "mission_outputs.h"
#include "scenario/load.h"
#include "scenario/single_box.h"
#include "sim/faults_yaml.h"
#include "sim/mission.h"
#include "sim/replay.h"
#include "sim/result_json.h"
#include "strategies/registry.h"

namespace si::cli {
namespace {

struct RunArgs {
  std::string scenario = kDefaultScenario;
  std::string caric_dir;
  std::string fleet;
  std::string strategy = "waypoints";
  std::string strategy_config;
  std::string faults;
  double time_limit_s = 0.0;
  std::uint64_t seed = 0;
  std::string out_dir;
  std::string comm = "line-of-sight";
  bool comm_given = false;
  bool single_box = false;
  std::string result_file;
  int threads = 0;
  bool json = false;
  bool quiet = false;
};

std::string ConfigJson(const RunArgs& args, const Scenario& scenario, const sim::MissionConfig& config) {
  nlohmann::json j;
  j["scenario"] = scenario.name();
  j["scenario_source"] = scenario.spec().source;
  j["strategy"] = config.strategy;
  j["strategy_config"] = args.strategy_config;
  j["faults_file"] = args.faults;
  j["faults"] = nlohmann::json::parse(sim::FaultScheduleJson(config.faults));
  j["fleet"] = args.fleet;
  j["seed"] = config.seed;
  j["time_limit_s"] = config.time_limit_s > 0 ? config.time_limit_s : scenario.time_limit_s();
  j["comm_mode"] = sim::CommModeName(config.comm_mode);
  j["single_box"] = args.single_box;
  if (config.depth_camera.enabled) {
    const auto& c = config.depth_camera;
    j["depth_camera"] = {{"hfov_deg", c.hfov_deg},
                         {"vfov_deg", c.vfov_deg},
                         {"width_px", c.width_px},
                         {"height_px", c.height_px},
                         {"max_range_m", c.max_range_m},
                         {"rate_hz", c.rate_hz},
                         {"mount", sim::DepthMountName(c.mount)}};
  } else {
    j["depth_camera"] = nullptr;
  }
  j["r_des_mm_per_px"] = scenario.r_des_mm_per_px();
  j["interest_points"] = scenario.interest_points().size();
  nlohmann::json roster = nlohmann::json::array();
  const auto fleet = config.fleet.explorers + config.fleet.photographers > 0 ? config.fleet : sim::FleetOf(scenario);
  for (const auto& v : sim::SelectFleet(scenario, fleet))
    roster.push_back({{"name", v.name}, {"role", RoleName(v.role)}});
  j["vehicles"] = roster;
  return j.dump();
}

int Run(const RunArgs& args) {
  std::optional<std::filesystem::path> caric;
  if (!args.caric_dir.empty()) caric = std::filesystem::path(args.caric_dir);
  auto scenario = LoadScenario(args.scenario, caric);
  if (!scenario) return Fail(scenario.error().message);
  if (args.single_box) {
    scenario = WithSingleBox(**scenario);
    if (!scenario) return Fail(scenario.error().message);
  }

  sim::MissionConfig config;
  config.strategy = args.strategy;
  config.seed = args.seed;
  config.time_limit_s = args.time_limit_s;
  config.threads = args.threads;
  config.comm_mode = args.comm == "unlimited" ? sim::CommMode::kUnlimited : sim::CommMode::kLineOfSight;
  if (!args.fleet.empty()) {
    auto fleet = sim::ParseFleet(args.fleet);
    if (!fleet) return Fail("--fleet: " + fleet.error().message);
    config.fleet = *fleet;
  }
  if (!args.faults.empty()) {
    auto faults = sim::LoadFaultSchedule(args.faults);
    if (!faults) return Fail("--faults: " + faults.error().message);
    config.faults = *faults;
    std::vector<std::string> nodes{"gcs"};
    const auto fleet =
        config.fleet.explorers + config.fleet.photographers > 0 ? config.fleet : sim::FleetOf(**scenario);
    for (const auto& v : sim::SelectFleet(**scenario, fleet)) nodes.push_back(v.name);
    if (auto s = sim::ValidateFaults(config.faults, nodes); !s)
      return Fail("--faults " + args.faults + ": " + s.error().message);
  }
  std::optional<std::filesystem::path> strategy_config;
  if (!args.strategy_config.empty()) strategy_config = std::filesystem::path(args.strategy_config);
  auto setup = strategies::MakeStrategy(args.strategy, strategy_config);
  if (!setup) return Fail("--strategy: " + setup.error().message);
  if (setup->comm) {
    if (args.comm_given && *setup->comm != config.comm_mode) {
      return Fail("--comm " + args.comm + ": strategy '" + args.strategy + "' runs with comm " +
                  sim::CommModeName(*setup->comm));
    }
    config.comm_mode = *setup->comm;
  }
  if (setup->depth_camera) config.depth_camera = *setup->depth_camera;
  const sim::PlannerFactory* factory = &setup->factory;

  const std::string config_json = ConfigJson(args, **scenario, config);
  const std::filesystem::path out(args.out_dir);
  auto opened = OpenMissionFolder(args.out_dir, config_json, **scenario);
  if (!opened) return Fail(opened.error().message);
  std::unique_ptr<sim::ReplayWriter> replay = std::move(*opened);

  Progress progress(!args.quiet);
  auto result = sim::RunMission(
      **scenario, config, *factory, [&](double t, double limit, double score) { progress(t, limit, score); },
      replay.get());
  progress.Done();
  if (!result) return Fail(result.error().message);

  const std::string json = sim::ResultToJson(*result, config_json);
  if (!args.result_file.empty()) {
    if (auto s = WriteFileAtomic(args.result_file, json + "\n"); !s) return Fail(s.error().message);
  }
  if (replay) {
    if (auto s = WriteMissionFiles(out, *result, json, *replay, "run"); !s) return Fail(s.error().message);
  }
  if (args.json) {
    std::cout << json << "\n";
  } else {
    PrintSummary(*result, (*scenario)->boxes().size());
    if (!args.out_dir.empty())
      std::cout << "wrote " << (out / "result.json").string() << ", timeline.csv, mission.replay, report.html\n";
  }
  return kExitOk;
}

}  // namespace

void AddRunCommand(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "fly one mission and score it as CARIC does");
  AddScenarioOptions(run, args->scenario, args->caric_dir, args->fleet);
  std::string strategies = "the planners every node runs (swarm-inspect strategy list):";
  for (const strategies::StrategyRow& row : strategies::Strategies())
    strategies += "\n  " + std::string(row.name) + ": " + row.summary;
  run->add_option("--strategy", args->strategy, strategies)
      ->check(CLI::IsMember(strategies::StrategyNames()))
      ->capture_default_str();
  run->add_option("--strategy-config", args->strategy_config, "the strategy's YAML file (waypoints: the waypoint list)")
      ->check(CLI::ExistingFile);
  run->add_option("--faults", args->faults, "a fault schedule YAML (kill, cut_links, stop_lidar)")
      ->check(CLI::ExistingFile);
  AddTimeLimitOption(run, args->time_limit_s);
  run->add_option("--seed", args->seed, "random seed")->capture_default_str();
  run->add_option("--out", args->out_dir, "write result.json, timeline.csv, mission.replay and report.html here");
  run->add_option("--comm", args->comm, "communication model (peer strategies set their own)")
      ->check(CLI::IsMember({"line-of-sight", "unlimited"}))
      ->capture_default_str();
  run->add_flag("--single-box", args->single_box,
                "replace the boxes by one axis-aligned box around them all (the paper's single-UAV setting)");
  run->add_option("--result-file", args->result_file,
                  "also write the result JSON to this file, atomically (what bench trials use)");
  run->add_option("--threads", args->threads, "worker threads (0: all cores)")->check(CLI::Range(0, 256));
  run->add_flag("--json", args->json, "print the result as one JSON object on stdout");
  run->add_flag("--quiet", args->quiet, "no progress bar");
  run->callback([&action, args, run] {
    args->comm_given = run->count("--comm") > 0;
    action = [args] { return Run(*args); };
  });
}

}  // namespace si::cli
