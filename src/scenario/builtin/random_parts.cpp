// The group kinds of `random:<seed>`, each drawn around the origin with its front towards -y: a
// lattice tower with braces and guy cables, a deck on columns, a slanted block beside a curved tank,
// a courtyard with a narrow gate, two tall towers facing each other across a gap of 8–30 m (sometimes
// joined by a sky bridge), a deck on top of two or three towers (boxes that overlap), and a dense
// lattice of members that hide each other (a scaffold), and a cluster of towers 8–16 m apart. `Style` makes them bigger
// (big sites), round and finely tessellated (heavy meshes) or boxed in overlapping boxes.

#include "scenario/builtin/random_parts.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace si::builtin::random_site {
namespace {

constexpr double kTallGroup_m = 24.0;  // a group taller than this gets a lower and an upper box

// A member from a to b: a square beam, or a round one of `sides` sides when sides > 4.
Frustum Member(const Vec3& a, const Vec3& b, double width_m, int sides) {
  const Vec3 axis = (b - a).normalized();
  const Vec3 across = std::abs(axis.z()) > 0.9 ? Vec3::UnitX() : Vec3::UnitZ();
  if (sides <= 4) return Frustum::Beam(a, b, width_m, width_m, across);
  return Frustum(RegularPolygon(a, axis, across, 0.5 * width_m, sides), b - a);
}

// A round tower of radius_m, stacked in `rings` sections whose radius swells and narrows a little.
void RoundTower(Draw& d, const Vec3& c, double radius_m, double height_m, int sides, int rings, Pieces& g) {
  const double waist = d.Uniform(0.75, 1.0);
  const auto radius_at = [&](double f) { return radius_m * (1.0 - (1.0 - waist) * std::sin(kPi * f)); };
  for (int k = 0; k < rings; ++k) {
    const double f0 = static_cast<double>(k) / rings;
    const double f1 = static_cast<double>(k + 1) / rings;
    const double r0 = radius_at(f0);
    const auto ring = RegularPolygon(c + Vec3(0, 0, f0 * height_m), Vec3::UnitZ(), Vec3::UnitX(), r0, sides);
    g.Add(Frustum(ring, Vec3(0, 0, (f1 - f0) * height_m), radius_at(f1) / r0));
  }
}

// A tower standing on the ground: a block, a tapered block or a round tower.
void Tower(Draw& d, const Style& s, const Vec3& c, double wx, double wy, double height, Pieces& g) {
  switch (d.Integer(0, 2)) {
    case 0:
      g.Add(Frustum::Cuboid(c + Vec3(0, 0, 0.5 * height), Vec3(wx, wy, height)));
      break;
    case 1: {
      const std::vector<Vec3> base = {c + Vec3(-0.5 * wx, -0.5 * wy, 0), c + Vec3(0.5 * wx, -0.5 * wy, 0),
                                      c + Vec3(0.5 * wx, 0.5 * wy, 0), c + Vec3(-0.5 * wx, 0.5 * wy, 0)};
      g.Add(Frustum(base, Vec3(0, 0, height), d.Uniform(0.55, 0.9)));
      break;
    }
    default:
      RoundTower(d, c, 0.5 * std::min(wx, wy), height, s.fine ? d.Integer(48, 96) : d.Integer(12, 20),
                 s.fine ? d.Integer(8, 16) : d.Integer(1, 3), g);
      break;
  }
}

void LatticeTower(Draw& d, const Style& s, Pieces& g) {
  const double height = d.Uniform(20.0, 45.0);
  const double foot = d.Uniform(4.0, 6.0) * s.scale;
  const double head = d.Uniform(1.5, 3.0);
  const double leg = d.Uniform(0.3, 0.5);
  const double brace = d.Uniform(0.12, 0.25);
  const int sides = s.fine ? d.Integer(10, 16) : 4;
  const auto corner = [&](int k, double z) -> Vec3 {
    const double half = 0.5 * (foot + (head - foot) * z / height);
    return Vec3((k == 0 || k == 3) ? -half : half, k < 2 ? -half : half, z);
  };
  for (int k = 0; k < 4; ++k) g.Add(Member(corner(k, 0.0), corner(k, height), leg, sides));
  const double panel = d.Uniform(3.0, 5.0);
  for (double z = panel; z < height - 0.5; z += panel) {
    for (int k = 0; k < 4; ++k) {
      g.Add(Member(corner(k, z), corner((k + 1) % 4, z), brace, sides));
      g.Add(Member(corner((k + 1) % 4, z - panel), corner(k, z), brace, sides));
    }
  }
  const int cables = d.Integer(0, 3);
  for (int k = 0; k < cables; ++k) {
    const double angle = d.Uniform(0.0, 2.0 * kPi);
    const double reach = d.Uniform(10.0, 16.0);
    const Vec3 anchor(reach * std::cos(angle), std::max(-8.0, reach * std::sin(angle)), 0.0);
    const Vec3 top(0, 0, height * d.Uniform(0.6, 0.95));
    g.Add(Frustum::Beam(anchor, top, 0.1, 0.1, Vec3::UnitZ().cross(top - anchor).normalized()), false);
  }
}

// A slab on columns, high enough to fly under, sometimes with a second, smaller slab above.
void Deck(Draw& d, const Style& s, Pieces& g) {
  const Mat3 R = Yaw(d.Uniform(0.0, kPi));
  const Vec3 size(d.Uniform(14.0, 24.0) * s.scale, d.Uniform(10.0, 16.0) * s.scale, d.Uniform(0.8, 1.5));
  const double height = d.Uniform(6.0, 14.0);
  g.Add(Frustum::Cuboid(Vec3(0, 0, height + 0.5 * size.z()), size, R));
  const double column = d.Uniform(0.6, 1.2);
  for (int k = 0; k < 4; ++k) {
    const Vec3 foot = R * Vec3(((k & 1) != 0 ? 0.4 : -0.4) * size.x(), ((k & 2) != 0 ? 0.4 : -0.4) * size.y(), 0.0);
    g.Add(Frustum::Cuboid(foot + Vec3(0, 0, 0.5 * (height + 0.2)), Vec3(column, column, height + 0.2), R));
  }
  if (d.Chance(0.5)) {
    const Vec3 upper(0.6 * size.x(), 0.6 * size.y(), size.z());
    const double gap = d.Uniform(4.0, 7.0);
    g.Add(Frustum::Cuboid(Vec3(0, 0, height + size.z() + gap + 0.5 * upper.z()), upper, R));
    const double post = column * 0.8;
    g.Add(Frustum::Cuboid(Vec3(0, 0, height + size.z() + 0.5 * gap), Vec3(post, post, gap + 0.2), R));
  }
}

// A block with slanted, leaning faces, and a curved tank beside it.
void SlantedAndCurved(Draw& d, const Style& s, Pieces& g) {
  const double w = d.Uniform(8.0, 14.0) * s.scale;
  const double l = d.Uniform(8.0, 14.0) * s.scale;
  const std::vector<Vec3> base = {Vec3(-6 - w, -0.5 * l, 0), Vec3(-6, -0.5 * l, 0), Vec3(-6, 0.5 * l, 0),
                                  Vec3(-6 - w, 0.5 * l, 0)};
  g.Add(Frustum(base, Vec3(d.Uniform(-4.0, 4.0), d.Uniform(-4.0, 4.0), d.Uniform(12.0, 30.0)), d.Uniform(0.4, 0.9)));
  const double radius = d.Uniform(3.0, 6.0) * s.scale;
  RoundTower(d, Vec3(4.0 + radius, 0, 0), radius, d.Uniform(10.0, 30.0),
             s.fine ? d.Integer(64, 128) : d.Integer(12, 16), s.fine ? d.Integer(6, 12) : 1, g);
}

// Four walls around a court with a gate a few metres wide in the south wall, sometimes a kiosk inside.
void Courtyard(Draw& d, const Style& s, Pieces& g) {
  const double side = d.Uniform(16.0, 24.0) * std::min(s.scale, 1.2);  // inner walls within 30 m
  const double height = d.Uniform(8.0, 15.0);
  const double thick = 1.0;
  const double gate = d.Uniform(4.0, 6.0);
  const double h = 0.5 * side;
  const Vec3 z(0, 0, 0.5 * height);
  g.Add(Frustum::Cuboid(Vec3(0, h, 0) + z, Vec3(side + thick, thick, height)));
  g.Add(Frustum::Cuboid(Vec3(-h, 0, 0) + z, Vec3(thick, side - thick, height)));
  g.Add(Frustum::Cuboid(Vec3(h, 0, 0) + z, Vec3(thick, side - thick, height)));
  const double piece = 0.5 * (side + thick - gate);
  g.Add(Frustum::Cuboid(Vec3(-h - 0.5 * thick + 0.5 * piece, -h, 0) + z, Vec3(piece, thick, height)));
  g.Add(Frustum::Cuboid(Vec3(h + 0.5 * thick - 0.5 * piece, -h, 0) + z, Vec3(piece, thick, height)));
  if (d.Chance(0.6)) {
    const double k = d.Uniform(0.2, 0.35) * side;
    g.Add(Frustum::Cuboid(Vec3(0, 0.1 * side, 0.5 * height), Vec3(k, k, height)));
  }
}

// Two tall towers facing each other across a gap, each in its own box; a sky bridge between them
// sometimes, in a box of its own.
void TwinTowers(Draw& d, const Style& s, Pieces& g) {
  const double gap = d.Uniform(8.0, 30.0);
  double x = -0.5 * gap;
  double low_top = 1e9;
  for (int side = 0; side < 2; ++side) {
    const double wx = d.Uniform(6.0, 12.0) * s.scale;
    const double wy = d.Uniform(8.0, 20.0) * s.scale;
    const double height = d.Uniform(18.0, 45.0);
    low_top = std::min(low_top, height);
    const std::size_t from = g.parts.size();
    Tower(d, s, Vec3(side == 0 ? x - 0.5 * wx : -x + 0.5 * wx, 0, 0), wx, wy, height, g);
    BoxTheGroup(d, s, from, g);
  }
  if (d.Chance(0.4)) {
    const std::size_t from = g.parts.size();
    const double z = d.Uniform(0.4, 0.8) * low_top;
    g.Add(Frustum::Cuboid(Vec3(0, 0, z), Vec3(gap + 1.0, d.Uniform(2.0, 4.0), d.Uniform(2.0, 3.5))));
    g.boxes.push_back(EnclosingBox(std::span(g.parts).subspan(from), Mat3::Identity(), kBoxMargin_m));
  }
}

// Two or three towers in a row with one deck across their tops (CARIC's mbs): a box per tower and one
// for the deck, overlapping where the deck sits on the towers.
void DeckOverTowers(Draw& d, const Style& s, Pieces& g) {
  const int n = d.Integer(2, 3);
  const double height = d.Uniform(18.0, 40.0);
  const double wy = d.Uniform(6.0, 12.0) * s.scale;
  const double gap = d.Uniform(8.0, 20.0);
  double x = 0.0;
  for (int k = 0; k < n; ++k) {
    const double wx = d.Uniform(6.0, 10.0) * s.scale;
    const std::size_t from = g.parts.size();
    g.Add(Frustum::Cuboid(Vec3(x + 0.5 * wx, 0, 0.5 * height), Vec3(wx, wy, height)));
    g.boxes.push_back(EnclosingBox(std::span(g.parts).subspan(from), Mat3::Identity(), kBoxMargin_m));
    x += wx + gap;
  }
  x -= gap;
  const double overhang = d.Uniform(3.0, 8.0);
  const Vec3 size(x + 2.0 * overhang, wy + d.Uniform(4.0, 10.0), d.Uniform(1.5, 3.0));
  const std::size_t from = g.parts.size();
  g.Add(Frustum::Cuboid(Vec3(0.5 * x, d.Uniform(-2.0, 2.0), height + 0.5 * size.z()), size));
  g.boxes.push_back(EnclosingBox(std::span(g.parts).subspan(from), Mat3::Identity(), kBoxMargin_m));
}

// A grid of 2×2 to 3×4 towers of different heights 8–16 m apart (more of them on a big site), in one
// box: their faces hide each other.
void TowerCluster(Draw& d, const Style& s, Pieces& g) {
  const int nx = s.scale > 1.0 ? d.Integer(3, 4) : d.Integer(2, 3);
  const int ny = d.Integer(2, 3);
  const double gap = d.Uniform(8.0, 16.0);
  const double w = d.Uniform(5.0, 10.0);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      Tower(d, s, Vec3(i * (w + gap), j * (w + gap), 0), w * d.Uniform(0.7, 1.0), w * d.Uniform(0.7, 1.0),
            d.Uniform(12.0, 40.0), g);
    }
  }
}

// A scaffold: a grid of bays with posts, ledgers and a few diagonal braces and plank floors.
void DenseLattice(Draw& d, const Style& s, Pieces& g) {
  const int nx = static_cast<int>((s.fine ? d.Integer(5, 8) : d.Integer(3, 6)) * std::min(s.scale, 1.5));
  const int ny = s.fine ? d.Integer(4, 6) : d.Integer(3, 5);
  const int nz = s.fine ? d.Integer(6, 12) : d.Integer(4, 10);
  const double bay = d.Uniform(2.5, 4.5);
  const double storey = d.Uniform(3.0, 4.0);
  const double member = d.Uniform(0.2, 0.35);
  const int sides = s.fine ? d.Integer(8, 12) : 4;
  const auto node = [&](int i, int j, int k) { return Vec3(i * bay, j * bay, k * storey); };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      for (int k = 0; k < nz; ++k) {
        if (k + 1 < nz) g.Add(Member(node(i, j, k), node(i, j, k + 1), member, sides));
        if (k == 0) continue;
        if (i + 1 < nx) g.Add(Member(node(i, j, k), node(i + 1, j, k), member, sides));
        if (j + 1 < ny) g.Add(Member(node(i, j, k), node(i, j + 1, k), member, sides));
        if (i + 1 < nx && j + 1 < ny && d.Chance(0.35)) {
          g.Add(Frustum::Cuboid(node(i, j, k) + Vec3(0.5 * bay, 0.5 * bay, 0.5 * member + 0.05),
                                Vec3(bay - member, bay - member, 0.1)));
        }
        if (i + 1 < nx && d.Chance(0.25)) g.Add(Member(node(i, j, k - 1), node(i + 1, j, k), 0.7 * member, sides));
      }
    }
  }
}

}  // namespace

Mat3 Yaw(double rad) {
  const double c = std::cos(rad);
  const double s = std::sin(rad);
  Mat3 R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

Frustum Moved(const Frustum& solid, const Mat3& R, const Vec3& t) {
  const auto& v = solid.vertices();
  const std::size_t n = v.size() / 2;
  std::vector<Vec3> base;
  Vec3 base_centre = Vec3::Zero();
  Vec3 top_centre = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    base.push_back(R * v[i] + t);
    base_centre += v[i];
    top_centre += v[n + i];
  }
  const double scale = (v[n + 1] - v[n]).norm() / (v[1] - v[0]).norm();
  return Frustum(std::move(base), R * ((top_centre - base_centre) / static_cast<double>(n)), scale);
}

OrientedBox Moved(const OrientedBox& box, const Mat3& R, const Vec3& t) {
  return OrientedBox{R * box.center_m + t, box.size_m, R * box.R_world_box};
}

void BoxTheGroup(Draw& d, const Style& style, std::size_t from, Pieces& group) {
  std::vector<Part> inspectable;
  for (std::size_t i = from; i < group.parts.size(); ++i) {
    if (group.parts[i].inspectable) inspectable.push_back(group.parts[i]);
  }
  const OrientedBox whole = EnclosingBox(inspectable, Mat3::Identity(), kBoxMargin_m);
  double top = 0.0;
  for (const auto& part : inspectable) top = std::max(top, part.solid.bounds().max_m.z());
  if (top <= kTallGroup_m) {
    group.boxes.push_back(whole);
    return;
  }
  // A lower and an upper box, meeting at half the height (or overlapping by a few metres there).
  const double overlap = style.overlap ? d.Uniform(2.0, 5.0) : 0.0;
  const double bottom = whole.center_m.z() - 0.5 * whole.size_m.z();
  const double upper_top = whole.center_m.z() + 0.5 * whole.size_m.z();
  const double lower_top = 0.5 * top + 0.5 * overlap;
  const double upper_bottom = 0.5 * top - 0.5 * overlap;
  const Vec3 c = whole.center_m;
  group.boxes.push_back(OrientedBox{Vec3(c.x(), c.y(), 0.5 * (bottom + lower_top)),
                                    Vec3(whole.size_m.x(), whole.size_m.y(), lower_top - bottom), Mat3::Identity()});
  group.boxes.push_back(OrientedBox{Vec3(c.x(), c.y(), 0.5 * (upper_bottom + upper_top)),
                                    Vec3(whole.size_m.x(), whole.size_m.y(), upper_top - upper_bottom),
                                    Mat3::Identity()});
}

Pieces DrawGroup(Draw& d, int kind, const Style& style) {
  Pieces g;
  switch (kind) {
    case 0:
      LatticeTower(d, style, g);
      break;
    case 1:
      Deck(d, style, g);
      break;
    case 2:
      SlantedAndCurved(d, style, g);
      break;
    case 3:
      Courtyard(d, style, g);
      break;
    case 4:
      TwinTowers(d, style, g);
      return g;
    case 5:
      DeckOverTowers(d, style, g);
      return g;
    case 6:
      DenseLattice(d, style, g);
      break;
    default:
      TowerCluster(d, style, g);
      break;
  }
  BoxTheGroup(d, style, 0, g);
  return g;
}

}  // namespace si::builtin::random_site
