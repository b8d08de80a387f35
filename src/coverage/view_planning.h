#pragma once
// From a mapped structure to the views that photograph it: the surface (occupied voxels inside the
// boxes with seen-free face neighbours, each with the normal those neighbours give), candidate views
// in front of it at the stand-off distance, and a greedy set cover of the surface by the candidates'
// fields of view with line of sight on the map.

#include <span>
#include <utility>
#include <vector>

#include "coverage/coverage_map.h"
#include "world/oriented_box.h"

namespace si::coverage {

struct SurfaceVoxel {
  VoxelIndex voxel;
  Vec3 center_m = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit, out of the structure
};

// Occupied voxels whose centre lies in a box grown by half a voxel, above the ground layer, with at
// least one seen-free face neighbour; the normal is the normalised sum of the directions to those
// neighbours. In VoxelIndex order.
std::vector<SurfaceVoxel> ExtractSurface(const CoverageMap& map, std::span<const OrientedBox> boxes);

struct ViewParams {
  double standoff_m = 6.3;
  double max_depth_m = 8.8;
  double min_depth_m = 1.5;
  double max_incidence_rad = 1.13;
  double half_hfov_rad = 0.59;  // the camera's half field of view less the margin
  double half_vfov_rad = 0.42;
  double max_pitch_rad = 1.396;  // the gimbal's pitch limit (80 deg): steeper views are tilted up to it
  int candidate_stride_voxels = 2;
  int min_new_coverage = 3;
  // Where the stand-offs along the surface normal are not flyable (structure close in front of it),
  // directions tilted off the normal by these angles (about the vertical and a horizontal axis) are
  // tried, each below the incidence limit; empty: along the normal only.
  std::vector<double> tilt_rad;
};

// The camera's view frame for a look direction (the optical axis, tilted to the pitch limit).
struct ViewFrame {
  Vec3 forward = Vec3::UnitX();
  Vec3 left = Vec3::UnitY();
  Vec3 up = Vec3::UnitZ();
};
ViewFrame MakeViewFrame(const Vec3& look, double max_pitch_rad);

// True if a camera at `camera_m` with frame `f` sees surface voxel `s` within the params' depths, field
// of view and incidence (line of sight not checked here).
bool InView(const Vec3& camera_m, const ViewFrame& f, const SurfaceVoxel& s, const ViewParams& p);

struct View {
  Vec3 position_m = Vec3::Zero();
  Vec3 target_m = Vec3::Zero();  // the point the camera aims at
  std::vector<int> covers;      // surface indices it sees
};

// One candidate per cell of candidate_stride_voxels^3 (its first surface voxel): at the stand-off along
// the normal (or nearer, 0.8 and 0.6 of it, if that spot is not flyable), aimed at the voxel.
std::vector<View> CandidateViews(const CoverageMap& map, std::span<const SurfaceVoxel> surface, const ViewParams& p);

// For each surface voxel: whether one of `views` (position, aim point) sees it, by the candidates' rule.
// Used to leave out of a new plan the surface that views planned earlier see already.
std::vector<char> SeenByAny(const CoverageMap& map, std::span<const SurfaceVoxel> surface,
                            std::span<const std::pair<Vec3, Vec3>> views, const ViewParams& p);

// Greedy set cover: repeatedly the candidate seeing the most not yet covered surface voxels (ties: the
// lower index) while that is at least min_new_coverage. Returns the chosen candidates' indices in the
// order chosen.
std::vector<int> GreedyCover(std::span<const View> candidates, int surface_count, int min_new_coverage);

}  // namespace si::coverage
