#pragma once
// The pieces `random:<seed>` draws its sites from (random_structure.cpp lays them out): the seed's
// draw stream, moving a solid, the group kinds (random_parts.cpp) and the site's surroundings
// (random_clutter.cpp: a canopy over the spawns, clutter outside the boxes, neighbouring buildings).
// Internal to src/scenario/builtin.

#include <cstdint>
#include <vector>

#include "scenario/builtin/solids.h"

namespace si::builtin::random_site {

// The seed's stream (splitmix64): the same seed gives the same draws on every machine.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0);
  }
  int Integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(Next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }

 private:
  std::uint64_t state_;
};

// A rotation about z, built entry by entry (z stays exactly z).
Mat3 Yaw(double rad);
// The solid turned by R about the origin, then moved by t.
Frustum Moved(const Frustum& solid, const Mat3& R, const Vec3& t);
OrientedBox Moved(const OrientedBox& box, const Mat3& R, const Vec3& t);

// Parts and boxes of a group or a whole site.
struct Pieces {
  std::vector<Part> parts;
  std::vector<OrientedBox> boxes;
  void Add(Frustum solid, bool inspectable = true) { parts.push_back(Part{std::move(solid), inspectable}); }
};

// How a group is drawn: `scale` stretches footprints (big sites), `fine` rounds members with more
// sides and tessellates curved parts finer (heavy meshes), `overlap` lets a tall group's two boxes
// overlap instead of meeting.
struct Style {
  double scale = 1.0;
  bool fine = false;
  bool overlap = false;
};

constexpr double kBoxMargin_m = 1.5;

// One group around the origin (z up, its front towards -y), with its boxes. kind in [0, kGroupKinds).
constexpr int kGroupKinds = 8;
Pieces DrawGroup(Draw& d, int kind, const Style& style);

// The box around parts[from..] (inspectable ones), cut in a lower and an upper box when taller than
// 24 m (overlapping by a few metres with style.overlap).
void BoxTheGroup(Draw& d, const Style& style, std::size_t from, Pieces& group);

// A roof on columns over the spawn row [x_lo, x_hi] at y = 0, high and open enough to fly out
// sideways, with its box (which holds the spawns in its footprint).
Pieces DrawCanopy(Draw& d, double x_lo_m, double x_hi_m, bool fine);

// Something in the surroundings: a shed, a fence, a parked machine, a footing or a low wall (none
// inspectable), around `at` with yaw `yaw`. kind in [0, kClutterKinds).
constexpr int kClutterKinds = 5;
std::vector<Frustum> DrawClutter(Draw& d, int kind, const Vec3& at, double yaw);

// A neighbouring building (not inspectable): a block, a row of blocks or a round tower, its base
// centred on `at`, length_m long along x (along_x) or y, about `height_m` tall, 4–10 m deep.
std::vector<Frustum> DrawNeighbour(Draw& d, const Vec3& at, double length_m, bool along_x, double height_m, bool fine);

}  // namespace si::builtin::random_site
