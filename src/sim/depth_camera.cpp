#include "sim/depth_camera.h"

#include <cmath>
#include <limits>

namespace si::sim {

const char* DepthMountName(DepthMount mount) { return mount == DepthMount::kBody ? "body" : "gimbal"; }

Vec3 DepthImage::PixelDirection_C(int row, int col) const {
  const double u = 2.0 * (col + 0.5) / width_px - 1.0;   // -1 at the left edge
  const double v = 1.0 - 2.0 * (row + 0.5) / height_px;  // +1 at the top edge
  return Vec3(1.0, -u * std::tan(DegToRad(hfov_deg) / 2), v * std::tan(DegToRad(vfov_deg) / 2)).normalized();
}

bool DepthImage::PixelPoint_W(int row, int col, Vec3& point_W_m) const {
  const float depth = depth_m[static_cast<std::size_t>(row * width_px + col)];
  if (!std::isfinite(depth)) return false;
  const Vec3 d = PixelDirection_C(row, col);
  point_W_m = origin_W_m + R_world_cam * (d * (static_cast<double>(depth) / d.x()));
  return true;
}

bool ValidDepthCamera(const DepthCameraConfig& c) {
  return c.width_px > 0 && c.width_px <= 4096 && c.height_px > 0 && c.height_px <= 4096 && c.hfov_deg > 0 &&
         c.hfov_deg < 180 && c.vfov_deg > 0 && c.vfov_deg < 180 && c.max_range_m > 0 && std::isfinite(c.max_range_m) &&
         c.rate_hz > 0 && std::isfinite(c.rate_hz);
}

void RenderDepth(const RayCaster& caster, const DepthCameraConfig& config, const Vec3& origin_W_m,
                 const Mat3& R_world_cam, double time_s, DepthImage& image) {
  image.time_s = time_s;
  image.origin_W_m = origin_W_m;
  image.R_world_cam = R_world_cam;
  image.width_px = config.width_px;
  image.height_px = config.height_px;
  image.hfov_deg = config.hfov_deg;
  image.vfov_deg = config.vfov_deg;
  image.max_range_m = config.max_range_m;
  const std::size_t n = static_cast<std::size_t>(config.width_px) * static_cast<std::size_t>(config.height_px);
  std::vector<Ray> rays(n);
  std::vector<Vec3> directions(n);
  for (int row = 0; row < config.height_px; ++row) {
    for (int col = 0; col < config.width_px; ++col) {
      const std::size_t i = static_cast<std::size_t>(row * config.width_px + col);
      directions[i] = image.PixelDirection_C(row, col);
      // A ray reaching depth max_range_m along the axis is max_range / d.x long.
      rays[i] = Ray{origin_W_m, R_world_cam * directions[i], config.max_range_m / directions[i].x()};
    }
  }
  std::vector<RayHit> hits(n);
  caster.FirstHits(rays, hits);
  image.depth_m.assign(n, std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    if (hits[i].hit) image.depth_m[i] = static_cast<float>(hits[i].distance_m * directions[i].x());
  }
}

}  // namespace si::sim
