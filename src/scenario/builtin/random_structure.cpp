// `random:<seed>`: a structure nobody tuned for, drawn from a seed. One to three groups of parts stand
// north of the spawns, each of one kind that kills drones — a lattice tower with thin braces and
// guy cables, a deck on columns (an overhang to fly under), a slanted block beside a curved tank, a
// courtyard with a narrow gate — with a low part near the ground beside it. Each group has one or two
// inspection boxes (a tall group is cut in two), so there are 1–6. The draw is a splitmix64 stream of
// the seed: the same seed gives the same scenario on every machine.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/builtin/solids.h"

namespace si::builtin {
namespace {

constexpr double kPointSpacing_m = 1.0;
constexpr double kGroupSpacing_m = 48.0;  // between group centres, along x
constexpr double kGroupY_m = 40.0;        // the groups' centre line; spawns at y = kSpawnY_m
constexpr double kSpawnY_m = -12.0;
constexpr double kRandomBoxMargin_m = 1.5;
constexpr double kTallGroup_m = 24.0;  // a group taller than this gets a lower and an upper box

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {  // splitmix64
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

 private:
  std::uint64_t state_;
};

Mat3 Yaw(double rad) { return Eigen::AngleAxisd(rad, Vec3::UnitZ()).toRotationMatrix(); }

void Add(std::vector<Part>& parts, Frustum solid, bool inspectable = true) {
  parts.push_back(Part{std::move(solid), inspectable});
}

// Four tapered legs, horizontal rings and diagonal braces every few metres, and guy cables to the
// ground (obstacles only: a cable carries no points).
void LatticeTower(Draw& d, const Vec3& c, std::vector<Part>& parts) {
  const double height = d.Uniform(20.0, 45.0);
  const double foot = d.Uniform(4.0, 6.0);
  const double head = d.Uniform(1.5, 3.0);
  const double leg = d.Uniform(0.3, 0.5);
  const double brace = d.Uniform(0.12, 0.25);
  const auto corner = [&](int k, double z) -> Vec3 {
    const double half = 0.5 * (foot + (head - foot) * z / height);
    const double sx = (k == 0 || k == 3) ? -1.0 : 1.0;
    const double sy = k < 2 ? -1.0 : 1.0;
    return c + Vec3(sx * half, sy * half, z);
  };
  for (int k = 0; k < 4; ++k) Add(parts, Frustum::Beam(corner(k, 0.0), corner(k, height), leg, leg, Vec3::UnitX()));
  const double panel = d.Uniform(3.0, 5.0);
  for (double z = panel; z < height - 0.5; z += panel) {
    for (int k = 0; k < 4; ++k) {
      const Vec3 a = corner(k, z);
      const Vec3 b = corner((k + 1) % 4, z);
      const Vec3 low = corner((k + 1) % 4, z - panel);
      Add(parts, Frustum::Beam(a, b, brace, brace, Vec3::UnitZ()));
      Add(parts, Frustum::Beam(low, a, brace, brace, (b - a).normalized()));
    }
  }
  const int cables = d.Integer(0, 3);
  for (int k = 0; k < cables; ++k) {
    const double angle = d.Uniform(0.0, 2.0 * kPi);
    const double reach = d.Uniform(10.0, 16.0);
    const Vec3 anchor = c + Vec3(reach * std::cos(angle), std::max(-8.0, reach * std::sin(angle)), 0.0);
    const Vec3 top = c + Vec3(0, 0, height * d.Uniform(0.6, 0.95));
    Add(parts, Frustum::Beam(anchor, top, 0.1, 0.1, Vec3::UnitZ().cross(top - anchor).normalized()), false);
  }
}

// A slab on columns, high enough to fly under, sometimes with a second, smaller slab above.
void Deck(Draw& d, const Vec3& c, std::vector<Part>& parts) {
  const Mat3 R = Yaw(d.Uniform(0.0, kPi));
  const Vec3 size(d.Uniform(14.0, 24.0), d.Uniform(10.0, 16.0), d.Uniform(0.8, 1.5));
  const double height = d.Uniform(6.0, 14.0);
  Add(parts, Frustum::Cuboid(c + Vec3(0, 0, height + 0.5 * size.z()), size, R));
  const double column = d.Uniform(0.6, 1.2);
  for (int k = 0; k < 4; ++k) {
    const Vec3 local(((k & 1) != 0 ? 0.4 : -0.4) * size.x(), ((k & 2) != 0 ? 0.4 : -0.4) * size.y(), 0.0);
    const Vec3 foot = c + R * local;
    Add(parts, Frustum::Cuboid(foot + Vec3(0, 0, 0.5 * (height + 0.2)), Vec3(column, column, height + 0.2), R));
  }
  if (d.Integer(0, 1) == 1) {
    const Vec3 upper(0.6 * size.x(), 0.6 * size.y(), size.z());
    const double gap = d.Uniform(4.0, 7.0);
    Add(parts, Frustum::Cuboid(c + Vec3(0, 0, height + size.z() + gap + 0.5 * upper.z()), upper, R));
    const double post = column * 0.8;
    Add(parts, Frustum::Cuboid(c + Vec3(0, 0, height + size.z() + 0.5 * gap), Vec3(post, post, gap + 0.2), R));
  }
}

// A block with slanted, leaning faces, and a curved tank (a many-sided prism) beside it.
void SlantedAndCurved(Draw& d, const Vec3& c, std::vector<Part>& parts) {
  const double w = d.Uniform(8.0, 14.0);
  const double l = d.Uniform(8.0, 14.0);
  const std::vector<Vec3> base = {c + Vec3(-6 - w, -0.5 * l, 0), c + Vec3(-6, -0.5 * l, 0), c + Vec3(-6, 0.5 * l, 0),
                                  c + Vec3(-6 - w, 0.5 * l, 0)};
  Add(parts, Frustum(base, Vec3(d.Uniform(-4.0, 4.0), d.Uniform(-4.0, 4.0), d.Uniform(12.0, 30.0)), d.Uniform(0.4, 0.9)));
  const double radius = d.Uniform(3.0, 6.0);
  const std::vector<Vec3> ring = RegularPolygon(c + Vec3(4.0 + radius, 0, 0), Vec3::UnitZ(), Vec3::UnitX(), radius, d.Integer(12, 16));
  Add(parts, Frustum(ring, Vec3(0, 0, d.Uniform(10.0, 30.0)), d.Uniform(0.7, 1.0)));
}

// Four walls around a court with a gate a few metres wide in one of them.
void Courtyard(Draw& d, const Vec3& c, std::vector<Part>& parts) {
  const double side = d.Uniform(16.0, 24.0);
  const double height = d.Uniform(8.0, 15.0);
  const double thick = 1.0;
  const double gate = d.Uniform(4.0, 6.0);
  const double h = 0.5 * side;
  const Vec3 z(0, 0, 0.5 * height);
  Add(parts, Frustum::Cuboid(c + Vec3(0, h, 0) + z, Vec3(side + thick, thick, height)));
  Add(parts, Frustum::Cuboid(c + Vec3(-h, 0, 0) + z, Vec3(thick, side - thick, height)));
  Add(parts, Frustum::Cuboid(c + Vec3(h, 0, 0) + z, Vec3(thick, side - thick, height)));
  // The south wall in two pieces around the gate.
  const double piece = 0.5 * (side + thick - gate);
  Add(parts, Frustum::Cuboid(c + Vec3(-h - 0.5 * thick + 0.5 * piece, -h, 0) + z, Vec3(piece, thick, height)));
  Add(parts, Frustum::Cuboid(c + Vec3(h + 0.5 * thick - 0.5 * piece, -h, 0) + z, Vec3(piece, thick, height)));
}

double Top(const std::vector<Part>& parts, std::size_t from) {
  double top = 0.0;
  for (std::size_t i = from; i < parts.size(); ++i) {
    if (parts[i].inspectable) top = std::max(top, parts[i].solid.bounds().max_m.z());
  }
  return top;
}

}  // namespace

ScenarioSpec MakeRandomScenario(std::uint64_t seed, double point_spacing_m) {
  Draw d(seed);
  ScenarioSpec spec = BuiltinSpec("random:" + std::to_string(seed), 300.0, 1.5);
  std::vector<Part> parts;
  std::vector<OrientedBox> boxes;
  const int groups = d.Integer(1, 3);
  for (int g = 0; g < groups; ++g) {
    const Vec3 c(kGroupSpacing_m * (g - 0.5 * (groups - 1)) + d.Uniform(-5.0, 5.0), kGroupY_m + d.Uniform(-6.0, 6.0), 0.0);
    const std::size_t first = parts.size();
    switch (d.Integer(0, 3)) {
      case 0: LatticeTower(d, c, parts); break;
      case 1: Deck(d, c, parts); break;
      case 2: SlantedAndCurved(d, c, parts); break;
      default: Courtyard(d, c, parts); break;
    }
    // A low part near the ground beside it.
    const Vec3 low(d.Uniform(3.0, 6.0), d.Uniform(3.0, 6.0), d.Uniform(0.8, 2.0));
    Add(parts, Frustum::Cuboid(c + Vec3(d.Uniform(-14.0, 14.0), -16.0, 0.5 * low.z()), low, Yaw(d.Uniform(0.0, kPi))));
    std::vector<Part> inspectable;
    for (std::size_t i = first; i < parts.size(); ++i) {
      if (parts[i].inspectable) inspectable.push_back(parts[i]);
    }
    const OrientedBox whole = EnclosingBox(inspectable, Mat3::Identity(), kRandomBoxMargin_m);
    const double top = Top(parts, first);
    if (top > kTallGroup_m) {
      // A lower and an upper box, meeting at half the height.
      const double bottom = whole.center_m.z() - 0.5 * whole.size_m.z();
      const double cut = 0.5 * top;
      const double upper_top = whole.center_m.z() + 0.5 * whole.size_m.z();
      boxes.push_back(OrientedBox{Vec3(whole.center_m.x(), whole.center_m.y(), 0.5 * (bottom + cut)),
                                  Vec3(whole.size_m.x(), whole.size_m.y(), cut - bottom), Mat3::Identity()});
      boxes.push_back(OrientedBox{Vec3(whole.center_m.x(), whole.center_m.y(), 0.5 * (cut + upper_top)),
                                  Vec3(whole.size_m.x(), whole.size_m.y(), upper_top - cut), Mat3::Identity()});
    } else {
      boxes.push_back(whole);
    }
  }
  Structure structure = AssembleStructure(parts, boxes, point_spacing_m > 0.0 ? point_spacing_m : kPointSpacing_m);
  spec.mesh = std::move(structure.mesh);
  spec.interest_points = std::move(structure.interest_points);
  spec.boxes = std::move(boxes);
  const double half_site = kGroupSpacing_m * 1.5 + 30.0;
  AppendGroundQuad(spec.mesh, -half_site, kSpawnY_m - 30.0, half_site, kGroupY_m + 50.0);
  spec.gcs_position_m = GroundStation(-16.0, kSpawnY_m);
  spec.vehicles = {GroundSpawn("jurong", Role::kExplorer, -10.0, kSpawnY_m),
                   GroundSpawn("raffles", Role::kExplorer, -4.0, kSpawnY_m),
                   GroundSpawn("sentosa", Role::kPhotographer, 2.0, kSpawnY_m),
                   GroundSpawn("changi", Role::kPhotographer, 8.0, kSpawnY_m),
                   GroundSpawn("nanyang", Role::kPhotographer, 14.0, kSpawnY_m)};
  return spec;
}

}  // namespace si::builtin
