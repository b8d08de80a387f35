#include "sim/comms.h"

#include <algorithm>

namespace si::sim {

std::array<Vec3, 6> AntennaPoints(const Vec3& position_m, double antenna_offset_m) {
  const double a = antenna_offset_m;
  Vec3 below = position_m - Vec3(0, 0, a);
  below.z() = std::max(below.z(), 0.1);
  return {position_m + Vec3(a, 0, 0), position_m - Vec3(a, 0, 0), position_m + Vec3(0, a, 0),
          position_m - Vec3(0, a, 0), position_m + Vec3(0, 0, a), below};
}

bool SegmentTouchesCylinder(const Segment& segment, const VerticalCylinder& body) {
  if (body.radius_m <= 0.0) return false;
  // Clip the segment to the cylinder's slab, then compare the xy distance of the clipped part to the axis.
  const Vec3 d = segment.to_m - segment.from_m;
  double t0 = 0.0;
  double t1 = 1.0;
  const double z_lo = body.center_m.z() - body.half_height_m;
  const double z_hi = body.center_m.z() + body.half_height_m;
  if (std::abs(d.z()) < 1e-12) {
    if (segment.from_m.z() < z_lo || segment.from_m.z() > z_hi) return false;
  } else {
    double ta = (z_lo - segment.from_m.z()) / d.z();
    double tb = (z_hi - segment.from_m.z()) / d.z();
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  const Eigen::Vector2d a = (segment.from_m + t0 * d).head<2>() - body.center_m.head<2>();
  const Eigen::Vector2d b = (segment.from_m + t1 * d).head<2>() - body.center_m.head<2>();
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab).norm() <= body.radius_m;
}

namespace {

struct Bounds {
  Vec3 lo;
  Vec3 hi;
};

Bounds Around(const std::array<Vec3, 6>& a, const std::array<Vec3, 6>& b) {
  Bounds box{a[0], a[0]};
  for (const auto* points : {&a, &b}) {
    for (const Vec3& p : *points) {
      box.lo = box.lo.cwiseMin(p);
      box.hi = box.hi.cwiseMax(p);
    }
  }
  return box;
}

// True if the cylinder's bounding box meets `box` (closed): only then can it touch a segment inside it.
bool Reaches(const VerticalCylinder& body, const Bounds& box) {
  if (body.radius_m <= 0.0) return false;
  const Vec3 half(body.radius_m, body.radius_m, body.half_height_m);
  return ((body.center_m - half).array() <= box.hi.array()).all() &&
         ((body.center_m + half).array() >= box.lo.array()).all();
}

}  // namespace

void Topology::Update(const RayCaster& caster, std::span<const CommNode> nodes, bool unlimited) {
  if (count_ != nodes.size()) {
    count_ = nodes.size();
    links_.assign(count_ * count_, 0);
    hints_.assign(count_ * count_, 0);
  }
  // One thread: a parallel loop over the pairs of a 2E3P fleet (15) at 50 Hz made the whole mission
  // 20% slower on two cores (waking the other worker costs more than the pairs).
  bodies_.resize(count_);
  last_rays_ = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    for (std::size_t j = i + 1; j < count_; ++j) last_rays_ += UpdatePair(caster, nodes, unlimited, i, j, bodies_);
  }
}

std::size_t Topology::UpdatePair(const RayCaster& caster, std::span<const CommNode> nodes, bool unlimited,
                                 std::size_t i, std::size_t j, std::vector<std::size_t>& bodies) {
  std::array<Segment, kSegmentsPerPair> candidates;
  std::array<std::uint8_t, kSegmentsPerPair> index;
  std::array<std::uint8_t, kSegmentsPerPair> occluded;
  std::size_t rays = 0;
  const std::size_t pair = i * count_ + j;
  const bool was_linked = links_[pair] != 0;
  bool linked = false;
  if (nodes[i].alive && nodes[j].alive) {
    linked = unlimited;
    const auto pa = AntennaPoints(nodes[i].position_m, nodes[i].antenna_offset_m);
    const auto pb = AntennaPoints(nodes[j].position_m, nodes[j].antenna_offset_m);
    // Only bodies that reach into the box around both nodes' antenna points can block a segment.
    std::size_t near = 0;
    const Bounds span = Around(pa, pb);
    for (std::size_t m = 0; m < count_; ++m) {
      if (m != i && m != j && nodes[m].alive && Reaches(nodes[m].body, span)) bodies[near++] = m;
    }
    // The segments not blocked by those bodies, the last clear one first: a link that held at the
    // last update usually holds through the same segment, at the cost of one ray.
    std::size_t n = 0;
    for (std::size_t s = 0; s < kSegmentsPerPair && !linked; ++s) {
      const std::uint8_t k = static_cast<std::uint8_t>((hints_[pair] + s) % kSegmentsPerPair);
      const Segment segment{pa[k / 6], pb[k % 6]};
      bool blocked = false;
      for (std::size_t b = 0; b < near && !blocked; ++b) blocked = SegmentTouchesCylinder(segment, nodes[bodies[b]].body);
      if (blocked) continue;
      candidates[n] = segment;
      index[n++] = k;
    }
    if (!linked && n > 0) {
      if (was_linked) {
        // One ray at a time, stopping at the first clear one.
        for (std::size_t c = 0; c < n && !linked; ++c) {
          ++rays;
          if (!caster.Occluded(candidates[c])) {
            linked = true;
            hints_[pair] = index[c];
          }
        }
      } else {
        // Probably still blocked: every segment is needed to show it, cast as one coherent batch.
        rays += n;
        caster.Occluded(std::span<const Segment>(candidates.data(), n), std::span<std::uint8_t>(occluded.data(), n));
        for (std::size_t c = 0; c < n && !linked; ++c) {
          if (occluded[c] == 0) {
            linked = true;
            hints_[pair] = index[c];
          }
        }
      }
    }
  }
  links_[pair] = links_[j * count_ + i] = linked ? 1 : 0;
  return rays;
}

std::vector<std::pair<std::uint16_t, std::uint16_t>> Topology::Pairs() const {
  std::vector<std::pair<std::uint16_t, std::uint16_t>> pairs;
  for (std::size_t i = 0; i < count_; ++i) {
    for (std::size_t j = i + 1; j < count_; ++j) {
      if (Linked(i, j)) pairs.emplace_back(static_cast<std::uint16_t>(i), static_cast<std::uint16_t>(j));
    }
  }
  return pairs;
}

}  // namespace si::sim
