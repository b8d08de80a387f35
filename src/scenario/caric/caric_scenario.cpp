#include "scenario/caric/caric_scenario.h"

#include <algorithm>

#include "scenario/caric/box_description.h"
#include "scenario/caric/launch_file.h"
#include "scenario/caric/world_file.h"
#include "scenario/pcd.h"
#include "world/ray_caster.h"

namespace si {
namespace {

// The GCS drop starts this far above its spawn point, so that a spawn slightly inside the surface still
// finds it.
constexpr double kGcsDropStart_m = 1.0;

// The GCS sits on the surface below its spawn point (docs/caric-rules.md §3). The ground plane
// z = 0 is a surface too: a hit below it, or no hit at all, puts the GCS on the ground.
Vec3 DropToSurface(const TriangleMesh& mesh, const Vec3& spawn_m) {
  const RayCaster caster(mesh);
  Ray ray;
  ray.origin_m = spawn_m + Vec3(0.0, 0.0, kGcsDropStart_m);
  ray.direction = -Vec3::UnitZ();
  const RayHit hit = caster.FirstHit(ray);
  const double z = hit.hit ? ray.origin_m.z() - hit.distance_m : 0.0;
  return Vec3(spawn_m.x(), spawn_m.y(), std::max(z, 0.0));
}

}  // namespace

const std::vector<std::string>& CaricScenarioNames() {
  static const std::vector<std::string> names = {"mbs", "hangar", "crane"};
  return names;
}

std::optional<double> CaricDesiredResolution(const std::string& name) {
  // docs/caric-rules.md §13, mm per pixel.
  if (name == "mbs") return 2.0;
  if (name == "hangar") return 1.0;
  if (name == "crane") return 1.5;
  return std::nullopt;
}

Expected<ScenarioSpec> LoadCaricScenario(const std::filesystem::path& caric_dir, const std::string& name) {
  const auto r_des = CaricDesiredResolution(name);
  if (!r_des) {
    std::string valid;
    for (const auto& n : CaricScenarioNames()) valid += (valid.empty() ? "" : ", ") + n;
    return Error{"unknown CARIC scenario '" + name + "', expected one of: " + valid};
  }
  const std::string where = "CARIC scenario '" + name + "' in " + caric_dir.string() + ": ";
  const auto models_dir = caric_dir / "models";
  const auto model_dir = models_dir / name;

  auto mesh = LoadCaricWorldMesh(caric_dir / "worlds" / (name + ".world"), models_dir);
  if (!mesh) return Error{where + mesh.error().message};
  auto points = LoadInterestPointsPcd(model_dir / (name + "_interest_points.pcd"));
  if (!points) return Error{where + points.error().message};
  auto boxes = LoadCaricBoxes(model_dir / "bounding_boxes" / "box_description.yaml");
  if (!boxes) return Error{where + boxes.error().message};
  auto launch = LoadCaricLaunch(caric_dir / "launch" / ("run_" + name + ".launch"));
  if (!launch) return Error{where + launch.error().message};
  if (mesh->TriangleCount() == 0) return Error{where + "the world's meshes have no triangles"};

  ScenarioSpec spec;
  spec.name = name;
  spec.source = caric_dir.string();
  spec.gcs_position_m = DropToSurface(*mesh, launch->gcs_position_m);
  spec.mesh = std::move(*mesh);
  spec.boxes = std::move(*boxes);
  spec.interest_points = std::move(*points);
  spec.vehicles = std::move(launch->vehicles);
  spec.time_limit_s = launch->mission_duration_s;
  spec.r_des_mm_per_px = *r_des;
  if (auto status = ValidateScenarioSpec(spec); !status) return Error{where + status.error().message};
  return spec;
}

}  // namespace si
