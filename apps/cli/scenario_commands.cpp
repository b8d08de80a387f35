#include "scenario_commands.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "exit_codes.h"
#include "scenario/builtin/builtin.h"
#include "scenario/caric/caric_scenario.h"
#include "scenario/export.h"
#include "scenario/load.h"
#include "scenario/site_measures.h"

namespace si::cli {
namespace {

struct ScenarioArgs {
  std::string scenario = kDefaultScenario;
  std::string caric_dir;
  bool json = false;
  std::string out_dir;
};

std::optional<std::filesystem::path> CaricDir(const ScenarioArgs& args) {
  if (args.caric_dir.empty()) return std::nullopt;
  return std::filesystem::path(args.caric_dir);
}

nlohmann::json ToJson(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json MeasuresJson(const SiteMeasures& m) {
  return {{"closest_spawns_m", m.closest_spawns_m},
          {"spawns_or_gcs_under_box", m.spawns_or_gcs_under_box},
          {"spawns_and_gcs", m.spawns_and_gcs},
          {"surface_outside_boxes_share", m.surface_outside_boxes_share},
          {"hidden_faces_share", m.hidden_faces_share},
          {"box_area_per_s_m2", m.box_area_per_s_m2},
          {"boxes_overlap", m.boxes_overlap},
          {"centre_distance_m", m.centre_distance_m},
          {"line_of_sight_blocked", m.line_of_sight_blocked}};
}

nlohmann::json InfoJson(const Scenario& s) {
  nlohmann::json boxes = nlohmann::json::array();
  for (const auto& b : s.boxes()) {
    const Mat3& R = b.R_world_box;
    boxes.push_back({{"center_m", ToJson(b.center_m)},
                     {"size_m", ToJson(b.size_m)},
                     {"yaw_deg", RadToDeg(b.Yaw())},
                     {"rotation", {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)}}});
  }
  nlohmann::json vehicles = nlohmann::json::array();
  for (const auto& v : s.vehicles()) {
    vehicles.push_back({{"name", v.name},
                        {"role", RoleName(v.role)},
                        {"position_m", ToJson(v.position_m)},
                        {"yaw_deg", RadToDeg(v.yaw_rad)}});
  }
  const Aabb bounds = s.mesh().Bounds();
  return {{"name", s.name()},
          {"source", s.spec().source},
          {"triangles", s.mesh().TriangleCount()},
          {"bounds_m", {{"min", ToJson(bounds.min_m)}, {"max", ToJson(bounds.max_m)}}},
          {"boxes", boxes},
          {"interest_points", s.interest_points().size()},
          {"vehicles", vehicles},
          {"gcs_m", ToJson(s.gcs_position_m())},
          {"time_limit_s", s.time_limit_s()},
          {"r_des_mm_per_px", s.r_des_mm_per_px()},
          {"site_measures", MeasuresJson(MeasureSite(s))}};
}

std::string Point(const Vec3& v) { return fmt::format("({:.1f}, {:.1f}, {:.1f})", v.x(), v.y(), v.z()); }

void PrintInfo(const Scenario& s) {
  const Aabb bounds = s.mesh().Bounds();
  std::cout << fmt::format("scenario {}  ({})\n", s.name(), s.spec().source);
  std::cout << fmt::format(
      "  structure        {} triangles, x {:.1f}..{:.1f} m, y {:.1f}..{:.1f} m, z {:.1f}..{:.1f} m\n",
      s.mesh().TriangleCount(), bounds.min_m.x(), bounds.max_m.x(), bounds.min_m.y(), bounds.max_m.y(),
      bounds.min_m.z(), bounds.max_m.z());
  std::cout << fmt::format("  boxes            {}\n", s.boxes().size());
  for (std::size_t i = 0; i < s.boxes().size(); ++i) {
    const auto& b = s.boxes()[i];
    std::cout << fmt::format("    box {:<3} centre {}  size {} m  yaw {:.1f} deg\n", i, Point(b.center_m),
                             Point(b.size_m), RadToDeg(b.Yaw()));
  }
  std::cout << fmt::format("  interest points  {}\n", s.interest_points().size());
  std::cout << fmt::format("  GCS              {}\n", Point(s.gcs_position_m()));
  std::cout << fmt::format("  vehicles         {}\n", s.vehicles().size());
  for (const auto& v : s.vehicles()) {
    std::cout << fmt::format("    {:<10} {:<12} at {}  yaw {:.0f} deg\n", v.name, RoleName(v.role), Point(v.position_m),
                             RadToDeg(v.yaw_rad));
  }
  std::cout << fmt::format("  time limit       {:g} s\n", s.time_limit_s());
  std::cout << fmt::format("  r_des            {:g} mm/px\n", s.r_des_mm_per_px());
  const SiteMeasures m = MeasureSite(s);
  std::cout << fmt::format(
      "  what is hard     closest spawns {:.1f} m apart; {} of {} spawns and GCS under a box; {:.0f}% of the "
      "surface outside the boxes;\n                   {:.0f}% of the points face structure within 30 m; {:.1f} m2 of "
      "box footprint per s; boxes {}overlap;\n                   centre {:.0f} m from the origin; line of sight "
      "{}blocked (site_measures.h)\n",
      m.closest_spawns_m, m.spawns_or_gcs_under_box, m.spawns_and_gcs, 100.0 * m.surface_outside_boxes_share,
      100.0 * m.hidden_faces_share, m.box_area_per_s_m2, m.boxes_overlap ? "" : "do not ", m.centre_distance_m,
      m.line_of_sight_blocked ? "" : "not ");
}

void AddScenarioOptions(CLI::App& command, ScenarioArgs& args) {
  command
      .add_option("--scenario", args.scenario,
                  "built-in name (" + fmt::format("{}", fmt::join(BuiltinScenarioNames(), ", ")) +
                      "), CARIC name with --caric, or a scenario YAML file")
      ->capture_default_str();
  command
      .add_option("--caric", args.caric_dir, "a caric_mission checkout; names mbs, hangar, crane then load its files")
      ->check(CLI::ExistingDirectory);
}

}  // namespace

void AddScenarioCommands(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<ScenarioArgs>();
  CLI::App* scenario = app.add_subcommand("scenario", "list, describe and export scenarios");
  scenario->require_subcommand(1);

  CLI::App* list = scenario->add_subcommand("list", "the built-in scenarios and the CARIC names");
  list->callback([&action] {
    action = [] {
      for (const auto& name : BuiltinScenarioNames()) {
        std::cout << name << (name == kDefaultScenario ? "  (built-in, default)\n" : "  (built-in)\n");
      }
      std::cout << "random:<seed>  (built-in, a structure drawn from the seed, e.g. random:7)\n";
      for (const auto& name : CaricScenarioNames()) std::cout << name << "  (CARIC, needs --caric DIR)\n";
      return kExitOk;
    };
  });

  CLI::App* info =
      scenario->add_subcommand("info", "summary of one scenario: triangles, boxes, points, spawns, limits");
  AddScenarioOptions(*info, *args);
  info->add_flag("--json", args->json, "print one JSON object instead of text");
  info->callback([&action, args] {
    action = [args] {
      auto loaded = LoadScenario(args->scenario, CaricDir(*args));
      if (!loaded) return Fail(loaded.error().message);
      if (args->json) {
        std::cout << InfoJson(**loaded).dump(2) << "\n";
      } else {
        PrintInfo(**loaded);
      }
      return kExitOk;
    };
  });

  CLI::App* exporter = scenario->add_subcommand("export", "write a scenario as STL + PCD + YAML files");
  exporter
      ->add_option("name", args->scenario, "the scenario to export (built-in name, CARIC name with --caric, or YAML)")
      ->required();
  exporter->add_option("--caric", args->caric_dir, "a caric_mission checkout")->check(CLI::ExistingDirectory);
  exporter->add_option("--out", args->out_dir, "output folder (created if missing)")->required();
  exporter->callback([&action, args] {
    action = [args] {
      auto spec = LoadScenarioSpec(args->scenario, CaricDir(*args));
      if (!spec) return Fail(spec.error().message);
      auto files = ExportScenario(*spec, args->out_dir);
      if (!files) return Fail(files.error().message);
      std::cout << "wrote " << files->yaml.string() << ", " << files->mesh.string() << ", "
                << files->interest_points.string() << "\n";
      return kExitOk;
    };
  });
}

}  // namespace si::cli
