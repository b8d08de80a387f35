#pragma once
// The project's ray-casting interface. Embree 3 is behind it (ray_caster.cpp); nothing else includes
// Embree. Built once from a mesh, then immutable: every query is const and safe to call from many
// threads at once.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "world/mesh.h"

namespace si {

struct Ray {
  Vec3 origin_m = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  // any non-zero length; normalised by the caster
  double max_distance_m = std::numeric_limits<double>::infinity();
};

struct RayHit {
  bool hit = false;
  double distance_m = std::numeric_limits<double>::infinity();  // along the normalised direction
  std::uint32_t triangle = 0;                                    // index into the mesh's triangles
  Vec3 normal_W = Vec3::Zero();                                  // unit geometric normal, facing the ray
};

// A straight segment from `from_m` to `to_m`.
struct Segment {
  Vec3 from_m = Vec3::Zero();
  Vec3 to_m = Vec3::Zero();
};

// A vehicle body: a vertical cylinder around its centre (docs/caric-rules.md §3).
struct VerticalCylinder {
  Vec3 center_m = Vec3::Zero();
  double radius_m = 0.0;
  double half_height_m = 0.0;
};

struct OverlapOptions {
  // Triangles whose three vertices all lie within this height of z = 0 are ground and never touch a
  // body (the mbs mesh carries its own ground surface). Negative: no triangle is ground.
  double ground_tolerance_m = 0.05;
};

class RayCaster {
 public:
  explicit RayCaster(const TriangleMesh& mesh);
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  [[nodiscard]] const TriangleMesh& mesh() const;

  // The nearest hit within max_distance_m, if any.
  [[nodiscard]] RayHit FirstHit(const Ray& ray) const;
  // True if the segment, shortened by `end_margin_m` at its `to` end, hits the mesh (any hit).
  [[nodiscard]] bool Occluded(const Segment& segment, double end_margin_m = 0.0) const;

  // Batched versions: out[i] answers in[i]. Single thread (the calling one). FirstHits and Occluded
  // use Embree's coherent stream API (about twice the speed of single calls on lidar scans). Hit/miss and distance
  // always agree with the single calls; where a ray passes exactly through an edge shared by two
  // triangles, which of them is reported may differ. Results are deterministic for the same input.
  void FirstHits(std::span<const Ray> rays, std::span<RayHit> hits) const;
  void Occluded(std::span<const Segment> segments, std::span<std::uint8_t> occluded,
                double end_margin_m = 0.0) const;
  // Only the distance of each ray's nearest hit (+inf for none), as FirstHits gives it: no triangle,
  // no normal. Rays of one origin (a lidar scan) go through Embree in 16-wide packets.
  void HitDistances(std::span<const Ray> rays, std::span<double> distance_m) const;
  // Same answers as FirstHits, spread over the TBB worker threads.
  void FirstHitsParallel(std::span<const Ray> rays, std::span<RayHit> hits) const;

  // True if any non-ground triangle touches the closed cylinder.
  [[nodiscard]] bool Overlaps(const VerticalCylinder& body, const OverlapOptions& options = {}) const;

  // Distance from p to the closest point of the mesh, if that is within max_distance_m. Ground
  // triangles count unless `ground_tolerance_m` >= 0 marks them (as in OverlapOptions).
  [[nodiscard]] std::optional<double> ClosestDistance(const Vec3& p_W, double max_distance_m,
                                                      double ground_tolerance_m = -1.0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace si
