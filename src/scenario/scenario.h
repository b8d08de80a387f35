#pragma once
// A Scenario is the immutable description of one mission: the structure, the boxes to inspect, the
// interest points that score, the GCS, the vehicles' spawns and roles, the limits and the sensor and
// vehicle parameters. It is assembled as a plain ScenarioSpec, checked once by Scenario::Build, and
// only read after that (shared as std::shared_ptr<const Scenario>).

#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/math.h"
#include "world/interest_point.h"
#include "world/mesh.h"
#include "world/oriented_box.h"

namespace si {

enum class Role { kExplorer, kPhotographer };
const char* RoleName(Role role);  // "explorer" / "photographer"

struct VehicleSpawn {
  std::string name;
  Role role = Role::kExplorer;
  Vec3 position_m = Vec3::Zero();  // body origin; CARIC spawns at z = 0.1
  double yaw_rad = 0.0;
  bool operator==(const VehicleSpawn& other) const = default;
};

// Camera of every UAV (docs/caric-rules.md §6).
struct CameraConfig {
  double hfov_deg = 80.0;
  double vfov_deg = 60.0;
  Vec3 mount_B_m = Vec3(0.2, 0.0, -0.3);  // camera origin in the body frame
  double focal_length_m = 0.016;
  double pixel_size_m = 4.35e-6;
  double exposure_s = 0.001;
  double capture_period_s = 0.1;
  bool operator==(const CameraConfig& other) const = default;
};

struct GimbalConfig {
  double pitch_limit_deg = 80.0;  // positive pitch looks down
  double yaw_limit_deg = 90.0;    // relative to the body heading
  double rate_limit_dps = 60.0;
  double angle_mode_gain_per_s = 20.0;
  double update_rate_hz = 20.0;
  bool operator==(const GimbalConfig& other) const = default;
};

// Body, controller and antenna of one vehicle class (docs/caric-rules.md §3, §4, §7).
struct VehicleModel {
  double mass_kg = 2.5;
  double body_radius_m = 0.63;
  double body_half_height_m = 0.16;
  double omega_xy = 2.0;
  double omega_z = 4.0;
  double zeta_xy = 1.0;
  double zeta_z = 1.1;
  Vec3 k_integral = Vec3(0.03, 0.03, 0.07);
  double max_tilt_deg = 45.0;
  double antenna_offset_m = 0.2;
  bool has_lidar = true;
  bool operator==(const VehicleModel& other) const = default;
};
VehicleModel ExplorerModel();
VehicleModel PhotographerModel();

struct ScenarioSpec {
  std::string name;
  std::string source;  // where it came from: "builtin", a YAML path or a CARIC folder
  TriangleMesh mesh;
  std::vector<OrientedBox> boxes;
  std::vector<InterestPoint> interest_points;
  Vec3 gcs_position_m = Vec3::Zero();
  std::vector<VehicleSpawn> vehicles;
  double time_limit_s = 0.0;
  double r_des_mm_per_px = 0.0;
  CameraConfig camera;
  GimbalConfig gimbal;
  VehicleModel explorer = ExplorerModel();
  VehicleModel photographer = PhotographerModel();
};

class Scenario {
 public:
  // Checks everything (finite numbers, box sizes > 0, unit normals, unique vehicle names, limits > 0)
  // and freezes the spec. The error names the scenario and the offending item.
  static Expected<std::shared_ptr<const Scenario>> Build(ScenarioSpec spec);

  [[nodiscard]] const ScenarioSpec& spec() const { return spec_; }
  [[nodiscard]] const std::string& name() const { return spec_.name; }
  [[nodiscard]] const TriangleMesh& mesh() const { return spec_.mesh; }
  [[nodiscard]] const std::vector<OrientedBox>& boxes() const { return spec_.boxes; }
  [[nodiscard]] const std::vector<InterestPoint>& interest_points() const { return spec_.interest_points; }
  [[nodiscard]] const std::vector<VehicleSpawn>& vehicles() const { return spec_.vehicles; }
  [[nodiscard]] const Vec3& gcs_position_m() const { return spec_.gcs_position_m; }
  [[nodiscard]] double time_limit_s() const { return spec_.time_limit_s; }
  [[nodiscard]] double r_des_mm_per_px() const { return spec_.r_des_mm_per_px; }
  [[nodiscard]] const VehicleModel& model(Role role) const {
    return role == Role::kExplorer ? spec_.explorer : spec_.photographer;
  }

 private:
  explicit Scenario(ScenarioSpec spec) : spec_(std::move(spec)) {}
  ScenarioSpec spec_;
};

// Validation alone, without building (used by Build and by tests).
Status ValidateScenarioSpec(const ScenarioSpec& spec);

}  // namespace si
