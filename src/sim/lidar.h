#pragma once
// The explorers' rotating VLP-16 (docs/caric-rules.md §5): 16 beams over ±15° elevation, 440
// azimuths, 10 Hz, returns kept for 0.9 m < r < 50 m, on a servo 0.2 m above the body centre tilting
// about the body x axis in a triangle wave between −90° and +90° at 45°/s (8 s period).

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/math.h"
#include "world/ray_caster.h"

namespace si::sim {

struct LidarConfig {
  int beams = 16;
  double elevation_half_range_deg = 15.0;
  int azimuth_samples = 440;
  double min_range_m = 0.9;
  double max_range_m = 50.0;
  Vec3 mount_B_m = Vec3(0.0, 0.0, 0.2);
  double tilt_amplitude_deg = 90.0;
  double tilt_rate_dps = 45.0;
};

// A scan as delivered to the explorer's planner: world-frame points, the exact sensor origin and, for
// a scan made by a Lidar, the sensor's attitude (servo tilt included) when it was taken, as a real
// lidar's frame comes with its transform.
struct LidarScan {
  double time_s = 0.0;
  Vec3 origin_W_m = Vec3::Zero();
  std::vector<Vec3> points_W_m;
  std::optional<Mat3> R_world_sensor;
};

class Lidar {
 public:
  explicit Lidar(const LidarConfig& config = {});

  // Servo tilt (rad) at time t (triangle wave starting at 0 and rising).
  [[nodiscard]] double TiltAt(double time_s) const;

  // The beam rays of one scan from a body pose (R_world_body, p_world_body) at time t.
  void BuildRays(const Mat3& R_world_body, const Vec3& p_world_body, double time_s, std::vector<Ray>& rays) const;

  // The same rays in CastOrder(): ray k is BuildRays' ray CastOrder()[k], bit for bit.
  void BuildCastRays(const Mat3& R_world_body, const Vec3& p_world_body, double time_s, std::vector<Ray>& rays) const;

  // Casts one scan (single thread) and keeps returns in (min_range, max_range).
  void Scan(const RayCaster& caster, const Mat3& R_world_body, const Vec3& p_world_body, double time_s,
            LidarScan& scan) const;

  // The scan of `cast_rays` (BuildCastRays) whose nearest hits are at `cast_distances_m` (+inf: none),
  // as Scan makes it, points in BuildRays' order: for callers that cast the rays themselves (in
  // parallel pieces).
  void AssembleCast(std::span<const Ray> cast_rays, std::span<const double> cast_distances_m, const Mat3& R_world_body,
                    const Vec3& p_world_body, double time_s, LidarScan& scan) const;

  // The order in which a scan's rays are best cast: tiles of 4 azimuths x 4 beams, so that each
  // 16-ray packet is a tight bundle (azimuth-major order would fan a packet over the 30 deg of
  // elevation). order[k] is the index, in BuildRays' order, of the k-th ray to cast.
  [[nodiscard]] const std::vector<std::uint32_t>& CastOrder() const { return cast_order_; }

  // The rays of `scan` that returned nothing between min and max range, as world-frame unit vectors:
  // the sensor's own beam pattern at the scan's attitude, merged in order with its points (every
  // `azimuth_stride`-th azimuth). Open sky returns no point, so these are what says it is free (to
  // max range, beyond min range). False, and nothing, when the scan does not fit this lidar's pattern
  // (no attitude, another sensor, a point that is not on the next beam).
  bool SilentRays(const LidarScan& scan, int azimuth_stride, std::vector<Vec3>& directions_W) const;

  [[nodiscard]] const LidarConfig& config() const { return config_; }
  [[nodiscard]] int RaysPerScan() const { return config_.beams * config_.azimuth_samples; }

 private:
  LidarConfig config_;
  std::vector<Vec3> beam_directions_S_;  // unit vectors in the sensor frame before the servo tilt
  std::vector<Vec3> cast_directions_S_;  // the same in cast order
  std::vector<std::uint32_t> cast_order_;     // cast position -> index in BuildRays' order
  std::vector<std::uint32_t> cast_position_;  // the inverse: index in BuildRays' order -> cast position
};

}  // namespace si::sim
