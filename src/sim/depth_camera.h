#pragma once
// An optional pinhole depth camera (not part of CARIC), for strategies modelled on depth-camera
// planners such as FUEL. Off by default. Fixed to the body (FUEL's and RACER's drones): it looks along
// the body's x axis and tilts with the body; or on the capture camera's gimbal, along its optical axis.
// Either way it sits at the capture camera's mount point.

#include <vector>

#include "core/math.h"
#include "world/ray_caster.h"

namespace si::sim {

enum class DepthMount { kBody, kGimbal };
const char* DepthMountName(DepthMount mount);  // "body", "gimbal"

struct DepthCameraConfig {
  bool enabled = false;
  int width_px = 64;
  int height_px = 48;
  double hfov_deg = 80.0;
  double vfov_deg = 64.0;
  double max_range_m = 4.5;
  double rate_hz = 10.0;
  DepthMount mount = DepthMount::kBody;
};

// Depth is the distance along the optical axis (camera x), as depth images store it; pixels without a
// return within max_range_m hold +infinity. Row 0 is the top of the image, column 0 its left edge.
struct DepthImage {
  double time_s = 0.0;
  Vec3 origin_W_m = Vec3::Zero();
  Mat3 R_world_cam = Mat3::Identity();  // x optical axis, y image-left, z image-up
  int width_px = 0;
  int height_px = 0;
  double hfov_deg = 0.0;
  double vfov_deg = 0.0;
  double max_range_m = 0.0;
  std::vector<float> depth_m;  // row-major, height_px x width_px

  // Unit direction of pixel (row, col) in the camera frame.
  [[nodiscard]] Vec3 PixelDirection_C(int row, int col) const;
  // World point of pixel (row, col), if it has a return.
  [[nodiscard]] bool PixelPoint_W(int row, int col, Vec3& point_W_m) const;
};

// Checks sizes (1..4096 px), FOVs in (0, 180) deg, range and rate > 0.
[[nodiscard]] bool ValidDepthCamera(const DepthCameraConfig& config);

void RenderDepth(const RayCaster& caster, const DepthCameraConfig& config, const Vec3& origin_W_m,
                 const Mat3& R_world_cam, double time_s, DepthImage& image);

}  // namespace si::sim
