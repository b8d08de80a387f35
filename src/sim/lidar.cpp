#include "sim/lidar.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace si::sim {

Lidar::Lidar(const LidarConfig& config) : config_(config) {
  SI_CHECK(config_.beams >= 1 && config_.azimuth_samples >= 1, "lidar needs at least one beam and one azimuth");
  SI_CHECK(config_.tilt_amplitude_deg > 0.0 && config_.tilt_rate_dps > 0.0, "lidar servo amplitude and rate > 0");
  // Azimuth-major order (all beams of one azimuth together, as the VLP-16 fires them); the rays are
  // cast in the tiles of CastOrder().
  const int beams = config_.beams;
  beam_directions_S_.reserve(static_cast<std::size_t>(RaysPerScan()));
  for (int a = 0; a < config_.azimuth_samples; ++a) {
    const double azimuth = 2.0 * kPi * a / config_.azimuth_samples;
    for (int b = 0; b < beams; ++b) {
      // Evenly spaced from −half to +half range: −15°, −13°, …, +15° for the VLP-16.
      const double elevation =
          beams == 1 ? 0.0 : DegToRad(config_.elevation_half_range_deg * (2.0 * b / (beams - 1) - 1.0));
      beam_directions_S_.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                      std::sin(elevation));
    }
  }
  constexpr int kTile = 4;
  for (int a0 = 0; a0 < config_.azimuth_samples; a0 += kTile) {
    for (int b0 = 0; b0 < beams; b0 += kTile) {
      for (int a = a0; a < std::min(a0 + kTile, config_.azimuth_samples); ++a) {
        for (int b = b0; b < std::min(b0 + kTile, beams); ++b) cast_order_.push_back(static_cast<std::uint32_t>(a * beams + b));
      }
    }
  }
  cast_position_.resize(cast_order_.size());
  cast_directions_S_.reserve(cast_order_.size());
  for (std::size_t k = 0; k < cast_order_.size(); ++k) {
    cast_position_[cast_order_[k]] = static_cast<std::uint32_t>(k);
    cast_directions_S_.push_back(beam_directions_S_[cast_order_[k]]);
  }
}

double Lidar::TiltAt(double time_s) const {
  // Triangle wave of amplitude A at the servo rate: 0 → +A → 0 → −A → 0, period 4A/rate (8 s).
  const double amplitude = config_.tilt_amplitude_deg;
  double phase = std::fmod(time_s * config_.tilt_rate_dps, 4.0 * amplitude);  // degrees travelled, [0, 4A)
  if (phase < 0.0) phase += 4.0 * amplitude;
  double tilt_deg = phase;
  if (phase > 3.0 * amplitude) {
    tilt_deg = phase - 4.0 * amplitude;
  } else if (phase > amplitude) {
    tilt_deg = 2.0 * amplitude - phase;
  }
  return DegToRad(tilt_deg);
}

namespace {

// The rays of `directions_S` from a body pose: the servo turns the sensor about the body x axis; the
// sensor sits at mount_B in the body frame.
Mat3 SensorAttitude(const Mat3& R_world_body, double tilt_rad) {
  return R_world_body * Eigen::AngleAxisd(tilt_rad, Vec3::UnitX()).toRotationMatrix();
}

void RaysFrom(const std::vector<Vec3>& directions_S, double tilt_rad, const LidarConfig& config,
              const Mat3& R_world_body, const Vec3& p_world_body, std::vector<Ray>& rays) {
  const Mat3 R_world_sensor = SensorAttitude(R_world_body, tilt_rad);
  const Vec3 origin_W = p_world_body + R_world_body * config.mount_B_m;
  rays.resize(directions_S.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    rays[i] = {.origin_m = origin_W, .direction = R_world_sensor * directions_S[i], .max_distance_m = config.max_range_m};
  }
}

}  // namespace

void Lidar::BuildRays(const Mat3& R_world_body, const Vec3& p_world_body, double time_s, std::vector<Ray>& rays) const {
  RaysFrom(beam_directions_S_, TiltAt(time_s), config_, R_world_body, p_world_body, rays);
}

void Lidar::BuildCastRays(const Mat3& R_world_body, const Vec3& p_world_body, double time_s,
                          std::vector<Ray>& rays) const {
  RaysFrom(cast_directions_S_, TiltAt(time_s), config_, R_world_body, p_world_body, rays);
}

void Lidar::Scan(const RayCaster& caster, const Mat3& R_world_body, const Vec3& p_world_body, double time_s,
                 LidarScan& scan) const {
  // Scratch per thread (missions cast with the per-vehicle scratch of sim::State instead): allocating
  // a scan's ~0.5 MB anew for every scan cost a page fault per 4 kB.
  thread_local std::vector<Ray> rays;
  thread_local std::vector<double> distances;
  BuildCastRays(R_world_body, p_world_body, time_s, rays);
  distances.resize(rays.size());
  caster.HitDistances(rays, distances);
  AssembleCast(rays, distances, R_world_body, p_world_body, time_s, scan);
}

void Lidar::AssembleCast(std::span<const Ray> cast_rays, std::span<const double> cast_distances_m,
                         const Mat3& R_world_body, const Vec3& p_world_body, double time_s, LidarScan& scan) const {
  SI_CHECK(cast_rays.size() == cast_position_.size() && cast_distances_m.size() == cast_position_.size(),
           "one ray and one distance per beam, in cast order");
  scan.time_s = time_s;
  scan.origin_W_m = p_world_body + R_world_body * config_.mount_B_m;
  scan.R_world_sensor = SensorAttitude(R_world_body, TiltAt(time_s));
  scan.points_W_m.clear();
  const auto kept = [&](double d) { return d > config_.min_range_m && d < config_.max_range_m; };
  scan.points_W_m.reserve(static_cast<std::size_t>(std::count_if(cast_distances_m.begin(), cast_distances_m.end(), kept)));
  for (const std::uint32_t k : cast_position_) {
    const double d = cast_distances_m[k];
    if (kept(d)) scan.points_W_m.push_back(cast_rays[k].origin_m + d * cast_rays[k].direction);
  }
}

bool Lidar::SilentRays(const LidarScan& scan, int azimuth_stride, std::vector<Vec3>& directions_W) const {
  directions_W.clear();
  if (!scan.R_world_sensor || azimuth_stride < 1) return false;
  const Mat3& R = *scan.R_world_sensor;
  // A point lies on its own beam to rounding (origin + distance x direction); neighbouring beams are
  // degrees apart.
  constexpr double kSameBeamCos = 1.0 - 1e-9;
  std::size_t next = 0;  // the first point not yet matched to a beam
  const auto beams = static_cast<std::size_t>(config_.beams);
  for (std::size_t i = 0; i < beam_directions_S_.size(); ++i) {
    const Vec3 direction = R * beam_directions_S_[i];
    if (next < scan.points_W_m.size()) {
      const Vec3 to = scan.points_W_m[next] - scan.origin_W_m;
      const double length = to.norm();
      if (length > 0.0 && direction.dot(to) > kSameBeamCos * length) {
        ++next;
        continue;
      }
    }
    if ((i / beams) % static_cast<std::size_t>(azimuth_stride) == 0) directions_W.push_back(direction);
  }
  if (next != scan.points_W_m.size()) {
    directions_W.clear();
    return false;
  }
  return true;
}

}  // namespace si::sim
