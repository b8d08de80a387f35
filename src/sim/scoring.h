#pragma once
// CARIC's score (docs/caric-rules.md §8, §9): which interest points one capture sees, how sharp
// (motion blur) and how finely resolved they are, per-vehicle best records and the GCS record.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/math.h"
#include "scenario/scenario.h"
#include "sim/depth_camera.h"
#include "sim/gimbal.h"
#include "sim/vehicle.h"
#include "world/ray_caster.h"

namespace si::sim {

// The camera of one capture: pose and the velocities needed for the blur term.
struct CameraPose {
  Vec3 position_W_m = Vec3::Zero();
  Mat3 R_world_cam = Mat3::Identity();          // x optical axis, y image-left, z image-up
  Vec3 linear_velocity_W_mps = Vec3::Zero();    // of the camera origin
  Vec3 angular_velocity_W_rps = Vec3::Zero();   // of the camera frame
};

// R_WC = Rz(ψ_body)·Rz(α_gimbal_yaw)·Ry(β_gimbal_pitch); origin p_body + R_WB·mount. Velocities follow
// the rigid-body chain world → body → stabilised frame → camera, including the gimbal rates.
CameraPose ComputeCameraPose(const VehicleState& vehicle, const GimbalState& gimbal, const CameraConfig& camera);

// The depth camera's pose (depth_camera.h), at the capture camera's mount point. kGimbal: the capture
// camera's pose. kBody: R_WC = R_WB (x forward, y left, z up), so it turns and tilts with the body;
// angular velocity the body's.
CameraPose ComputeDepthCameraPose(const VehicleState& vehicle, const GimbalState& gimbal, const CameraConfig& camera,
                                  DepthMount mount);

struct PointScore {
  std::uint32_t index = 0;  // into the scenario's interest points
  double q_blur = 0.0;
  double q_res = 0.0;
  double score = 0.0;       // q_blur·q_res
};

// Scores captures against a scenario. Immutable after construction; Score() is thread-safe.
class CaptureScorer {
 public:
  CaptureScorer(const Scenario& scenario, const RayCaster& caster);
  ~CaptureScorer();
  CaptureScorer(const CaptureScorer&) = delete;
  CaptureScorer& operator=(const CaptureScorer&) = delete;

  // R_vis = sqrt((l/cos(HFOV/2))² + (l·tan(VFOV/2))²) + 5 with l = (f/c)·0.001·r_des.
  [[nodiscard]] double VisibilityRadius_m() const;

  // Every point the capture scores at all (score ≥ 0.2), in increasing index order. Returns the number
  // of line-of-sight rays it cast (for the time profile).
  std::size_t Score(const CameraPose& pose, std::vector<PointScore>& out) const;

  // All terms for one point, ignoring the 0.2 threshold and line of sight (for tests and score-view).
  [[nodiscard]] PointScore ScorePointIgnoringOcclusion(const CameraPose& pose, std::uint32_t index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

constexpr double kMinCaptureScore = 0.2;
constexpr double kLineOfSightMargin_m = 0.025;

// Per-vehicle best records and the GCS record (docs/caric-rules.md §8.6, §9).
class ScoreBoard {
 public:
  ScoreBoard(std::size_t vehicles, std::size_t points);

  // Keeps, per point, the best score vehicle `v` ever captured.
  void RecordCapture(std::size_t vehicle, const std::vector<PointScore>& scores);
  // The GCS takes the max of its record and the vehicle's (called for alive vehicles in direct LOS).
  // Returns the number of points whose GCS record improved.
  std::size_t Upload(std::size_t vehicle);

  [[nodiscard]] double GcsScore() const;            // Σ of the GCS record
  [[nodiscard]] std::size_t GcsPointsDetected() const;  // points with a GCS record > 0
  [[nodiscard]] const std::vector<double>& GcsRecord() const { return gcs_; }
  [[nodiscard]] const std::vector<double>& VehicleRecord(std::size_t vehicle) const { return vehicles_[vehicle]; }

 private:
  std::vector<std::vector<double>> vehicles_;
  std::vector<std::uint8_t> new_since_upload_;  // per vehicle: its record improved since its last upload
  std::vector<double> gcs_;
};

}  // namespace si::sim
