#include "scenario/scenario.h"

#include <set>

namespace si {

const char* RoleName(Role role) { return role == Role::kExplorer ? "explorer" : "photographer"; }

VehicleModel ExplorerModel() { return VehicleModel{}; }

VehicleModel PhotographerModel() {
  VehicleModel m;
  m.mass_kg = 1.5;
  m.body_radius_m = 0.32;
  m.body_half_height_m = 0.08;
  m.omega_xy = 2.5;
  m.max_tilt_deg = 55.0;
  m.antenna_offset_m = 0.1;
  m.has_lidar = false;
  return m;
}

Status ValidateScenarioSpec(const ScenarioSpec& spec) {
  const std::string where = "scenario '" + spec.name + "'";
  if (spec.name.empty()) return Error{"scenario: the name is empty"};
  if (spec.mesh.TriangleCount() == 0) return Error{where + ": the structure mesh has no triangles"};
  if (auto s = spec.mesh.Validate(where + ": mesh"); !s) return s;
  if (spec.boxes.empty()) return Error{where + ": no bounding boxes"};
  for (std::size_t i = 0; i < spec.boxes.size(); ++i) {
    if (auto s = spec.boxes[i].Validate(where + ": box " + std::to_string(i)); !s) return s;
  }
  if (auto s = ValidateInterestPoints(spec.interest_points, where); !s) return s;
  if (!spec.gcs_position_m.allFinite()) return Error{where + ": GCS position is not finite"};
  if (spec.vehicles.empty()) return Error{where + ": no vehicles"};
  std::set<std::string> names;
  for (const auto& v : spec.vehicles) {
    if (v.name.empty()) return Error{where + ": a vehicle has an empty name"};
    if (v.name == "gcs") return Error{where + ": vehicle name 'gcs' is reserved for the ground station"};
    if (!names.insert(v.name).second) return Error{where + ": duplicate vehicle name '" + v.name + "'"};
    if (!v.position_m.allFinite() || !std::isfinite(v.yaw_rad)) {
      return Error{where + ": vehicle '" + v.name + "' has a non-finite spawn pose"};
    }
  }
  if (!(spec.time_limit_s > 0.0) || !std::isfinite(spec.time_limit_s)) {
    return Error{where + ": time limit must be a finite number of seconds > 0"};
  }
  if (!(spec.r_des_mm_per_px > 0.0) || !std::isfinite(spec.r_des_mm_per_px)) {
    return Error{where + ": r_des must be a finite number of mm per pixel > 0"};
  }
  const auto& c = spec.camera;
  if (!(c.hfov_deg > 0 && c.hfov_deg < 180 && c.vfov_deg > 0 && c.vfov_deg < 180)) {
    return Error{where + ": camera FOV must be in (0, 180) degrees"};
  }
  if (!(c.focal_length_m > 0 && c.pixel_size_m > 0 && c.exposure_s >= 0 && c.capture_period_s > 0) ||
      !c.mount_B_m.allFinite()) {
    return Error{where + ": camera focal length, pixel size and capture period must be > 0"};
  }
  for (const VehicleModel* m : {&spec.explorer, &spec.photographer}) {
    if (!(m->body_radius_m > 0 && m->body_half_height_m > 0 && m->mass_kg > 0 && m->max_tilt_deg > 0 &&
          m->max_tilt_deg < 90 && m->antenna_offset_m > 0)) {
      return Error{where + ": vehicle model values must be > 0 (tilt below 90 degrees)"};
    }
  }
  return Ok{};
}

Expected<std::shared_ptr<const Scenario>> Scenario::Build(ScenarioSpec spec) {
  if (auto s = ValidateScenarioSpec(spec); !s) return s.error();
  return std::shared_ptr<const Scenario>(new Scenario(std::move(spec)));
}

}  // namespace si
