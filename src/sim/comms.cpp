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

void Topology::Update(const RayCaster& caster, std::span<const CommNode> nodes, bool unlimited) {
  count_ = nodes.size();
  links_.assign(count_ * count_, 0);
  last_rays_ = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    for (std::size_t j = i + 1; j < count_; ++j) {
      if (!nodes[i].alive || !nodes[j].alive) continue;
      bool linked = unlimited;
      if (!linked) {
        const auto pa = AntennaPoints(nodes[i].position_m, nodes[i].antenna_offset_m);
        const auto pb = AntennaPoints(nodes[j].position_m, nodes[j].antenna_offset_m);
        for (std::size_t u = 0; u < pa.size() && !linked; ++u) {
          for (std::size_t v = 0; v < pb.size() && !linked; ++v) {
            const Segment segment{pa[u], pb[v]};
            bool blocked = false;
            for (std::size_t k = 0; k < count_ && !blocked; ++k) {
              if (k != i && k != j && nodes[k].alive) blocked = SegmentTouchesCylinder(segment, nodes[k].body);
            }
            if (blocked) continue;
            ++last_rays_;
            linked = !caster.Occluded(segment);
          }
        }
      }
      links_[i * count_ + j] = links_[j * count_ + i] = linked ? 1 : 0;
    }
  }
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
