#include "sim/scoring.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "core/check.h"

namespace si::sim {

CameraPose ComputeCameraPose(const VehicleState& vehicle, const GimbalState& gimbal, const CameraConfig& camera) {
  // The lever arm of the camera follows the full body attitude; the camera frame follows only the
  // body's yaw (stabilised frame S) and the gimbal angles.
  const Vec3 lever_W_m = vehicle.R_world_body() * camera.mount_B_m;
  const Mat3 R_world_gimbal_yaw = RotationZ(vehicle.yaw_rad) * RotationZ(gimbal.yaw_rad);  // Rz(ψ)·Rz(α)

  CameraPose pose;
  pose.position_W_m = vehicle.position_m + lever_W_m;
  pose.R_world_cam = R_world_gimbal_yaw * Eigen::AngleAxisd(gimbal.pitch_rad, Vec3::UnitY()).toRotationMatrix();
  // v_cam = v_body + ω_body × (R_WB·mount), all in W (m/s).
  pose.linear_velocity_W_mps = vehicle.velocity_mps + vehicle.angular_velocity_W_rps.cross(lever_W_m);
  // ω_cam = ψ̇·z_W + α̇·z_W + β̇·(Rz(ψ+α)·y) (rad/s, W). ψ̇ is taken as the z component of the body's world
  // angular velocity: S follows only the yaw, so roll and pitch rates do not turn the camera. (For
  // intrinsic Z-Y-X angles ω_z = ψ̇ − φ̇·sin θ: exact whenever the pitch θ or the roll rate φ̇ is 0.)
  const double yaw_rate_rps = vehicle.angular_velocity_W_rps.z() + gimbal.yaw_rate_rps;
  pose.angular_velocity_W_rps = yaw_rate_rps * Vec3::UnitZ() + gimbal.pitch_rate_rps * R_world_gimbal_yaw.col(1);
  return pose;
}

CameraPose ComputeDepthCameraPose(const VehicleState& vehicle, const GimbalState& gimbal, const CameraConfig& camera,
                                  DepthMount mount) {
  if (mount == DepthMount::kGimbal) return ComputeCameraPose(vehicle, gimbal, camera);
  const Mat3 R_world_body = vehicle.R_world_body();
  const Vec3 lever_W_m = R_world_body * camera.mount_B_m;
  CameraPose pose;
  pose.position_W_m = vehicle.position_m + lever_W_m;
  pose.R_world_cam = R_world_body;
  pose.linear_velocity_W_mps = vehicle.velocity_mps + vehicle.angular_velocity_W_rps.cross(lever_W_m);
  pose.angular_velocity_W_rps = vehicle.angular_velocity_W_rps;
  return pose;
}

struct CaptureScorer::Impl {
  // Cell coordinates of the uniform grid, flattened as (ix·ny + iy)·nz + iz so that the cells of one
  // (ix, iy) column are consecutive keys.
  using CellKey = std::int64_t;

  Impl(const Scenario& scenario, const RayCaster& ray_caster)
      : caster(ray_caster),
        camera(scenario.spec().camera),
        r_des_mm_per_px(scenario.r_des_mm_per_px()),
        half_hfov_rad(DegToRad(camera.hfov_deg) / 2.0),
        half_vfov_rad(DegToRad(camera.vfov_deg) / 2.0),
        visibility_radius_m(VisibilityRadius(camera, r_des_mm_per_px)),
        points(scenario.interest_points()) {
    BuildGrid();
  }

  static double VisibilityRadius(const CameraConfig& camera, double r_des_mm_per_px) {
    // l (m): the depth at which a frontal surface is seen at exactly r_des mm per pixel.
    const double l_m = camera.focal_length_m / camera.pixel_size_m * 0.001 * r_des_mm_per_px;
    const double half_h = DegToRad(camera.hfov_deg) / 2.0;
    const double half_v = DegToRad(camera.vfov_deg) / 2.0;
    return std::hypot(l_m / std::cos(half_h), l_m * std::tan(half_v)) + 5.0;
  }

  // Points sorted by grid cell, then by index; cell_keys[k] owns ordered[cell_begin[k] .. cell_begin[k+1]).
  void BuildGrid() {
    if (points.empty()) return;
    cell_m = visibility_radius_m;
    Aabb bounds;
    for (const auto& p : points) bounds.Extend(p.position_m);
    grid_origin_m = bounds.min_m;
    for (int axis = 0; axis < 3; ++axis) {
      dims[static_cast<std::size_t>(axis)] =
          static_cast<std::int64_t>(std::floor((bounds.max_m[axis] - bounds.min_m[axis]) / cell_m)) + 1;
    }
    std::vector<std::pair<CellKey, std::uint32_t>> keyed(points.size());
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      const Vec3 cell = ((points[i].position_m - grid_origin_m) / cell_m).array().floor();
      keyed[i] = {Key(static_cast<std::int64_t>(cell.x()), static_cast<std::int64_t>(cell.y()),
                      static_cast<std::int64_t>(cell.z())),
                  i};
    }
    std::sort(keyed.begin(), keyed.end());
    ordered.reserve(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      if (k == 0 || keyed[k].first != keyed[k - 1].first) {
        cell_keys.push_back(keyed[k].first);
        cell_begin.push_back(static_cast<std::uint32_t>(k));
      }
      ordered.push_back(keyed[k].second);
    }
    cell_begin.push_back(static_cast<std::uint32_t>(ordered.size()));
  }

  [[nodiscard]] CellKey Key(std::int64_t ix, std::int64_t iy, std::int64_t iz) const {
    return (ix * dims[1] + iy) * dims[2] + iz;
  }

  // Calls fn(index) for every point in the grid cells that the sphere of radius R_vis around
  // `center_m` touches (a superset of the candidates), each point once.
  template <class Fn>
  void ForEachNearbyPoint(const Vec3& center_m, Fn&& fn) const {
    if (points.empty()) return;
    std::array<std::int64_t, 3> lo{};
    std::array<std::int64_t, 3> hi{};
    for (int axis = 0; axis < 3; ++axis) {
      const auto a = static_cast<std::size_t>(axis);
      const double offset_m = center_m[axis] - grid_origin_m[axis];
      const double first = std::max(std::floor((offset_m - visibility_radius_m) / cell_m), 0.0);
      const double last =
          std::min(std::floor((offset_m + visibility_radius_m) / cell_m), static_cast<double>(dims[a] - 1));
      if (first > last) return;
      lo[a] = static_cast<std::int64_t>(first);
      hi[a] = static_cast<std::int64_t>(last);
    }
    for (std::int64_t ix = lo[0]; ix <= hi[0]; ++ix) {
      for (std::int64_t iy = lo[1]; iy <= hi[1]; ++iy) {
        const CellKey last_key = Key(ix, iy, hi[2]);
        auto it = std::lower_bound(cell_keys.begin(), cell_keys.end(), Key(ix, iy, lo[2]));
        for (; it != cell_keys.end() && *it <= last_key; ++it) {
          const auto k = static_cast<std::size_t>(it - cell_keys.begin());
          for (std::uint32_t j = cell_begin[k]; j < cell_begin[k + 1]; ++j) fn(ordered[j]);
        }
      }
    }
  }

  // Steps 1, 2, 4, 5 and 6 of docs/caric-rules.md §8 (§8.1-§8.6: everything but line of sight). All
  // terms are 0 for a point outside R_vis or the field of view.
  [[nodiscard]] PointScore Terms(const CameraPose& pose, std::uint32_t index) const {
    const InterestPoint& point = points[index];
    PointScore result;
    result.index = index;

    // 1. Candidate radius (m).
    const Vec3 r_W_m = point.position_m - pose.position_W_m;
    if (r_W_m.norm() > visibility_radius_m) return result;

    // 2. Field of view, in the camera frame (x optical axis, y image-left, z image-up).
    const Mat3 R_cam_world = pose.R_world_cam.transpose();
    const Vec3 p = R_cam_world * r_W_m;
    if (!(p.x() > 0.0)) return result;
    if (std::abs(std::atan(p.y() / p.x())) > half_hfov_rad) return result;
    if (std::abs(std::atan(p.z() / p.x())) > half_vfov_rad) return result;

    const double f_m = camera.focal_length_m;
    const double c_m = camera.pixel_size_m;

    // 4. Motion blur. The point is static in W; its velocity in the camera frame (m/s) comes from the
    // camera's linear and angular velocity. The image shift over the exposure is in pixels.
    const Vec3 v_p = R_cam_world * (-pose.linear_velocity_W_mps - pose.angular_velocity_W_rps.cross(r_W_m));
    const Vec3 p1 = p + v_p * camera.exposure_s;
    if (p1.x() > 0.0) {
      const double h_px = f_m * std::abs(p.y() / p.x() - p1.y() / p1.x()) / c_m;
      const double v_px = f_m * std::abs(p.z() / p.x() - p1.z() / p1.x()) / c_m;
      const double blur_px = std::max(h_px, v_px);
      result.q_blur = blur_px > 1.0 ? 1.0 / blur_px : 1.0;  // min(1/blur, 1), and 1 without blur
    }
    // else: the point crosses the image plane during the exposure (km/s speeds): no image, q_blur 0.

    // 5. Resolution. The surface directions are deliberately not normalised. a± and b± lie 0.5 mm either
    // side of p (for a unit direction), 1 mm apart: f·Δ(image coordinate) is the sensor extent (m) of
    // that 1 mm, f·Δ/c its pixels, so c/|f·Δ| is already mm of surface per pixel (no factor 1000).
    const Vec3 n = R_cam_world * point.normal_W;
    const Vec3 d_x(-n.z(), 0.0, n.x());
    const Vec3 d_y(-n.y(), n.x(), 0.0);
    const Vec3 a_plus = p + 0.0005 * d_x;
    const Vec3 a_minus = p - 0.0005 * d_x;
    const Vec3 b_plus = p + 0.0005 * d_y;
    const Vec3 b_minus = p - 0.0005 * d_y;
    // The spec skips a point with any x < 0; x = 0 (no projection) is skipped too.
    if (a_plus.x() > 0.0 && a_minus.x() > 0.0 && b_plus.x() > 0.0 && b_minus.x() > 0.0) {
      const double vertical_den = std::abs(f_m * a_plus.z() / a_plus.x() - f_m * a_minus.z() / a_minus.x());
      const double horizontal_den = std::abs(f_m * b_plus.y() / b_plus.x() - f_m * b_minus.y() / b_minus.x());
      if (vertical_den > 0.0 && horizontal_den > 0.0) {
        const double mm_per_px = std::max(c_m / vertical_den, c_m / horizontal_den);
        result.q_res = std::min(r_des_mm_per_px / mm_per_px, 1.0);
      }
    }

    // 6.
    result.score = result.q_blur * result.q_res;
    return result;
  }

  const RayCaster& caster;  // outlives the scorer
  CameraConfig camera;
  double r_des_mm_per_px;
  double half_hfov_rad;
  double half_vfov_rad;
  double visibility_radius_m;
  std::vector<InterestPoint> points;

  // Uniform grid over the points' bounding box, cells of edge R_vis (m).
  double cell_m = 1.0;
  Vec3 grid_origin_m = Vec3::Zero();
  std::array<std::int64_t, 3> dims{};
  std::vector<CellKey> cell_keys;         // sorted, occupied cells only
  std::vector<std::uint32_t> cell_begin;  // cell_keys.size() + 1 offsets into `ordered`
  std::vector<std::uint32_t> ordered;     // point indices grouped by cell
};

CaptureScorer::CaptureScorer(const Scenario& scenario, const RayCaster& caster)
    : impl_(std::make_unique<Impl>(scenario, caster)) {}

CaptureScorer::~CaptureScorer() = default;

double CaptureScorer::VisibilityRadius_m() const { return impl_->visibility_radius_m; }

std::size_t CaptureScorer::Score(const CameraPose& pose, std::vector<PointScore>& out) const {
  SI_CHECK(pose.position_W_m.allFinite() && pose.R_world_cam.allFinite(), "a finite camera pose");
  out.clear();
  impl_->ForEachNearbyPoint(pose.position_W_m, [&](std::uint32_t index) {
    const PointScore s = impl_->Terms(pose, index);
    if (s.score >= kMinCaptureScore) out.push_back(s);
  });

  // 3. Line of sight for the survivors only, in one batch from the camera origin.
  std::vector<Segment> segments(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    segments[i] = Segment{pose.position_W_m, impl_->points[out[i].index].position_m};
  }
  std::vector<std::uint8_t> occluded(out.size());
  impl_->caster.Occluded(segments, occluded, kLineOfSightMargin_m);
  const std::size_t rays = segments.size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (occluded[i] == 0) out[kept++] = out[i];
  }
  out.resize(kept);
  std::sort(out.begin(), out.end(), [](const PointScore& a, const PointScore& b) { return a.index < b.index; });
  return rays;
}

PointScore CaptureScorer::ScorePointIgnoringOcclusion(const CameraPose& pose, std::uint32_t index) const {
  SI_CHECK(index < impl_->points.size(), "an interest point index");
  return impl_->Terms(pose, index);
}

ScoreBoard::ScoreBoard(std::size_t vehicles, std::size_t points)
    : vehicles_(vehicles, std::vector<double>(points, 0.0)), new_since_upload_(vehicles, 0), gcs_(points, 0.0) {}

void ScoreBoard::RecordCapture(std::size_t vehicle, const std::vector<PointScore>& scores) {
  SI_CHECK(vehicle < vehicles_.size(), "a vehicle index");
  std::vector<double>& record = vehicles_[vehicle];
  for (const PointScore& s : scores) {
    SI_CHECK(s.index < record.size(), "an interest point index");
    if (s.score > record[s.index]) {
      record[s.index] = s.score;
      new_since_upload_[vehicle] = 1;
    }
  }
}

std::size_t ScoreBoard::Upload(std::size_t vehicle) {
  SI_CHECK(vehicle < vehicles_.size(), "a vehicle index");
  // The GCS record is the max over every upload, so a vehicle record that has not improved since its
  // last upload improves nothing (uploads run at 50 Hz, captures at 10 Hz).
  if (new_since_upload_[vehicle] == 0) return 0;
  new_since_upload_[vehicle] = 0;
  const std::vector<double>& record = vehicles_[vehicle];
  std::size_t improved = 0;
  for (std::size_t i = 0; i < gcs_.size(); ++i) {
    if (record[i] > gcs_[i]) {
      gcs_[i] = record[i];
      ++improved;
    }
  }
  return improved;
}

double ScoreBoard::GcsScore() const { return std::accumulate(gcs_.begin(), gcs_.end(), 0.0); }

std::size_t ScoreBoard::GcsPointsDetected() const {
  return static_cast<std::size_t>(std::count_if(gcs_.begin(), gcs_.end(), [](double s) { return s > 0.0; }));
}

}  // namespace si::sim
