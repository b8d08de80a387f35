#include "replay_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exit_codes.h"
#include "sim/replay.h"

namespace si::cli {
namespace {

struct DumpArgs {
  std::string run;
  std::string vehicle;
  double every_s = 0.0;
};

// The roster's names from the replay's header (the resolved configuration), "vehicle-<i>" where absent.
std::vector<std::string> VehicleNames(const sim::Replay& replay, std::size_t count) {
  std::vector<std::string> names;
  const auto header = nlohmann::json::parse(replay.header_json, nullptr, false);
  if (header.is_object() && header.contains("vehicles") && header["vehicles"].is_array()) {
    for (const auto& v : header["vehicles"]) {
      names.push_back(v.is_object() && v.contains("name") && v["name"].is_string() ? v["name"].get<std::string>() : "");
    }
  }
  names.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (names[i].empty()) names[i] = fmt::format("vehicle-{}", i);
  }
  return names;
}

int Dump(const DumpArgs& args) {
  std::filesystem::path path(args.run);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) path /= "mission.replay";
  auto replay = sim::LoadReplay(path);
  if (!replay) return Fail(replay.error().message);
  const std::size_t count = replay->frames.empty() ? 0 : replay->frames.front().vehicles.size();
  const std::vector<std::string> names = VehicleNames(*replay, count);
  bool found = args.vehicle.empty();
  for (const auto& n : names) found = found || n == args.vehicle;
  if (!found) return Fail("--vehicle " + args.vehicle + ": no such vehicle in " + path.string());
  std::vector<std::string> last_status(count, "\x01");
  std::vector<bool> last_alive(count, true);
  std::vector<double> last_print_s(count, -1e300);
  for (const sim::ReplayFrame& frame : replay->frames) {
    for (std::size_t i = 0; i < std::min(count, frame.vehicles.size()); ++i) {
      if (!args.vehicle.empty() && names[i] != args.vehicle) continue;
      const sim::ReplayVehicle& v = frame.vehicles[i];
      const bool changed = v.status != last_status[i] || v.alive != last_alive[i];
      const bool due = args.every_s > 0.0 && frame.time_s - last_print_s[i] >= args.every_s;
      if (!changed && !due) continue;
      std::cout << fmt::format("{:9.2f} s  {:<10} ({:7.2f}, {:7.2f}, {:6.2f})  {}{}\n", frame.time_s, names[i],
                               v.position_m.x(), v.position_m.y(), v.position_m.z(), v.alive ? "" : "LOST  ",
                               v.status.empty() ? "-" : v.status);
      last_status[i] = v.status;
      last_alive[i] = v.alive;
      last_print_s[i] = frame.time_s;
    }
  }
  return kExitOk;
}

}  // namespace

void AddReplayCommand(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<DumpArgs>();
  CLI::App* replay = app.add_subcommand("replay", "read a mission replay");
  replay->require_subcommand(1);
  CLI::App* dump = replay->add_subcommand("dump", "each vehicle's planner status changes (and positions) as text");
  dump->add_option("RUN", args->run, "a run folder (run --out) or a mission.replay file")
      ->required()
      ->check(CLI::ExistingPath);
  dump->add_option("--vehicle", args->vehicle, "only this vehicle");
  dump->add_option("--every", args->every_s, "also print each vehicle's position every S seconds")
      ->check(CLI::Range(0.0, 1e6));
  dump->callback([&action, args] { action = [args] { return Dump(*args); }; });
}

}  // namespace si::cli
