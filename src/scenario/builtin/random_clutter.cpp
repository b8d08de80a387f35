// The surroundings of a `random:<seed>` site: a canopy on columns over the spawn row (its box holds
// the spawns; its sides stay open, so a drone flies out under it at 5 m or more), clutter outside the
// boxes (sheds with hip roofs, fences with posts, parked machines with a boom, footings, low walls)
// and neighbouring buildings (a block, a row of blocks, a round tower) as long as the group's side
// they stand beside, which hide its faces. Only the canopy is inspectable.

#include <algorithm>
#include <cmath>
#include <vector>

#include "scenario/builtin/random_parts.h"

namespace si::builtin::random_site {
namespace {

// A cuboid standing on the ground around (x, y): size (wx, wy, h), bottom at z0.
Frustum Block(double x, double y, double z0, double wx, double wy, double h) {
  return Frustum::Cuboid(Vec3(x, y, z0 + 0.5 * h), Vec3(wx, wy, h));
}

void Shed(Draw& d, std::vector<Frustum>& out) {
  const double wx = d.Uniform(3.0, 8.0);
  const double wy = d.Uniform(3.0, 10.0);
  const double h = d.Uniform(2.5, 5.0);
  out.push_back(Block(0, 0, 0, wx, wy, h));
  const std::vector<Vec3> eaves = {Vec3(-0.5 * wx - 0.4, -0.5 * wy - 0.4, h), Vec3(0.5 * wx + 0.4, -0.5 * wy - 0.4, h),
                                   Vec3(0.5 * wx + 0.4, 0.5 * wy + 0.4, h), Vec3(-0.5 * wx - 0.4, 0.5 * wy + 0.4, h)};
  out.push_back(Frustum(eaves, Vec3(0, 0, d.Uniform(1.0, 2.0)), d.Uniform(0.2, 0.5)));
}

void Fence(Draw& d, std::vector<Frustum>& out) {
  const double length = d.Uniform(10.0, 30.0);
  const double h = d.Uniform(1.5, 2.5);
  out.push_back(Block(0, 0, 0, length, 0.1, h));
  for (double x = -0.5 * length; x <= 0.5 * length + 1e-9; x += 3.0) out.push_back(Block(x, 0, 0, 0.15, 0.15, h + 0.1));
}

void Machine(Draw& d, std::vector<Frustum>& out) {
  const double l = d.Uniform(4.0, 7.0);
  const double h = d.Uniform(1.5, 2.5);
  out.push_back(Block(0, 0, 0.3, 2.5, l, h));
  out.push_back(Block(0, 0.5 * l - 1.0, 0.3 + h, 1.8, 1.8, 1.6));
  const Vec3 root(0, 0.5 * l - 1.0, 0.3 + h + 0.8);
  const Vec3 tip = root + Vec3(0, -d.Uniform(3.0, 6.0), d.Uniform(3.0, 6.0));
  out.push_back(Frustum::Beam(root, tip, 0.4, 0.4, Vec3::UnitX()));
  for (int k = 0; k < 4; ++k) {  // wheels: short round stubs
    const Vec3 c((k & 1) != 0 ? 1.35 : -1.55, ((k & 2) != 0 ? 0.3 : -0.3) * l, 0.4);
    out.push_back(Frustum(RegularPolygon(c, Vec3::UnitX(), Vec3::UnitZ(), 0.4, 12), Vec3(0.2, 0, 0)));
  }
}

void Footings(Draw& d, std::vector<Frustum>& out) {
  const int n = d.Integer(1, 4);
  const double w = d.Uniform(2.0, 5.0);
  const double h = d.Uniform(0.4, 1.0);
  for (int k = 0; k < n; ++k) out.push_back(Block((k % 2) * (w + 3.0), (k / 2) * (w + 3.0), 0, w, w, h));
}

void LowWall(Draw& d, std::vector<Frustum>& out) {
  out.push_back(Block(0, 0, 0, d.Uniform(8.0, 20.0), d.Uniform(0.3, 0.5), d.Uniform(0.8, 1.5)));
}

}  // namespace

Pieces DrawCanopy(Draw& d, double x_lo_m, double x_hi_m, bool fine) {
  Pieces c;
  const double x0 = x_lo_m - d.Uniform(3.0, 6.0);
  const double x1 = x_hi_m + d.Uniform(3.0, 6.0);
  const double y0 = -d.Uniform(3.5, 5.0);
  const double y1 = d.Uniform(3.5, 5.0);
  const double under = d.Uniform(5.0, 9.0);
  const double thick = d.Uniform(0.5, 1.0);
  const double column = d.Uniform(0.5, 0.8);
  c.Add(Block(0.5 * (x0 + x1), 0.5 * (y0 + y1), under, x1 - x0, y1 - y0, thick));
  std::vector<double> xs = {x0 + 0.5 * column, x1 - 0.5 * column};
  if (x1 - x0 > 22.0) xs.push_back(0.5 * (x0 + x1));
  for (double x : xs) {
    for (double y : {y0 + 0.5 * column, y1 - 0.5 * column}) c.Add(Block(x, y, 0, column, column, under + 0.1));
  }
  if (fine) {  // rafters under the roof, across the row
    const double step = d.Uniform(1.5, 3.0);
    for (double x = x0 + step; x < x1 - 0.5 * step; x += step)
      c.Add(Block(x, 0.5 * (y0 + y1), under - 0.4, 0.2, y1 - y0, 0.45));
  }
  c.boxes.push_back(EnclosingBox(c.parts, Mat3::Identity(), kBoxMargin_m));
  return c;
}

std::vector<Frustum> DrawClutter(Draw& d, int kind, const Vec3& at, double yaw) {
  std::vector<Frustum> local;
  switch (kind) {
    case 0:
      Shed(d, local);
      break;
    case 1:
      Fence(d, local);
      break;
    case 2:
      Machine(d, local);
      break;
    case 3:
      Footings(d, local);
      break;
    default:
      LowWall(d, local);
      break;
  }
  std::vector<Frustum> out;
  for (const auto& f : local) out.push_back(Moved(f, Yaw(yaw), at));
  return out;
}

std::vector<Frustum> DrawNeighbour(Draw& d, const Vec3& at, double length_m, bool along_x, double height_m, bool fine) {
  std::vector<Frustum> out;
  const double depth = d.Uniform(4.0, 10.0);
  const double wx = along_x ? length_m : depth;
  const double wy = along_x ? depth : length_m;
  switch (length_m < 14.0 ? 2 : d.Integer(0, 1)) {
    case 0:
      out.push_back(Block(at.x(), at.y(), 0, wx, wy, height_m));
      break;
    case 1: {  // a row of two or three blocks with narrow gaps, of different heights
      const int n = d.Integer(2, 3);
      const double piece = (length_m - 2.0 * (n - 1)) / n;
      for (int k = 0; k < n; ++k) {
        const double offset = -0.5 * length_m + 0.5 * piece + k * (piece + 2.0);
        const Vec3 c = at + (along_x ? Vec3(offset, 0, 0) : Vec3(0, offset, 0));
        out.push_back(
            Block(c.x(), c.y(), 0, along_x ? piece : depth, along_x ? depth : piece, height_m * d.Uniform(0.8, 1.1)));
      }
      break;
    }
    default: {
      const double r = 0.5 * std::max(length_m, 8.0);
      const auto ring = RegularPolygon(at, Vec3::UnitZ(), Vec3::UnitX(), r, fine ? 64 : 20);
      out.push_back(Frustum(ring, Vec3(0, 0, height_m), d.Uniform(0.7, 1.0)));
      break;
    }
  }
  return out;
}

}  // namespace si::builtin::random_site
