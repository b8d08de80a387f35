#pragma once
// Line-of-sight communication (docs/caric-rules.md §7): six antenna points per node at ±a along
// the world axes (a = 0.2 m explorers, 0.1 m others; the −z point kept at z ≥ 0.1); two alive nodes are
// linked if any of the 36 segments between their antenna points is clear of the mesh and of the other
// vehicles' bodies. Recomputed at 50 Hz by the simulator.

#include <array>
#include <span>
#include <vector>

#include "world/ray_caster.h"

namespace si::sim {

struct CommNode {
  Vec3 position_m = Vec3::Zero();
  double antenna_offset_m = 0.1;
  bool alive = true;
  VerticalCylinder body;  // blocks other nodes' links; radius 0 for none
};

std::array<Vec3, 6> AntennaPoints(const Vec3& position_m, double antenna_offset_m);

// True if the segment passes through the closed cylinder.
bool SegmentTouchesCylinder(const Segment& segment, const VerticalCylinder& body);

class Topology {
 public:
  // Recomputes every pair. With `unlimited`, every pair of alive nodes is linked. Which segments are
  // cast, and in what order, depends on the last update (the links never do).
  void Update(const RayCaster& caster, std::span<const CommNode> nodes, bool unlimited);

  [[nodiscard]] bool Linked(std::size_t a, std::size_t b) const { return links_[a * count_ + b] != 0; }
  [[nodiscard]] std::size_t size() const { return count_; }
  // Removes the link between a and b until the next Update (an injected fault).
  void Cut(std::size_t a, std::size_t b) { links_[a * count_ + b] = links_[b * count_ + a] = 0; }
  // Linked pairs (a < b), in increasing order.
  [[nodiscard]] std::vector<std::pair<std::uint16_t, std::uint16_t>> Pairs() const;
  // Rays cast by the last Update (for the time profile).
  [[nodiscard]] std::size_t last_ray_count() const { return last_rays_; }

 private:
  static constexpr std::size_t kSegmentsPerPair = 36;
  // Pair (i, j), i < j; returns the rays cast. `bodies`: scratch of size() entries.
  std::size_t UpdatePair(const RayCaster& caster, std::span<const CommNode> nodes, bool unlimited, std::size_t i,
                         std::size_t j, std::vector<std::size_t>& bodies);
  std::size_t count_ = 0;
  std::vector<std::uint8_t> links_;
  std::vector<std::uint8_t> hints_;  // per pair: the segment (6 u + v) that was clear last time
  std::size_t last_rays_ = 0;
  std::vector<std::size_t> bodies_;  // scratch of UpdatePair: the bodies near a pair
};

}  // namespace si::sim
