#pragma once
// The world lattice of `cyclops` (shared/docs/peers/cyclops.md section 1): cubic cells of one edge over
// the world box, a 6-connected graph with unit edges. Cells are blocked when a coarse occupancy voxel's
// centre falls in them (monotone); a planning overlay adds the cells around other drones in sight and
// then every cell left with two open edges or fewer. Surface cells (blocked, centre in a box) give the
// viewpoints: their free face neighbours, each with one axis normal.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/math.h"
#include "world/oriented_box.h"

namespace si::cyclops {

using CellCoord = std::array<int, 3>;

// origin_m is the lattice's minimum corner; cell (i, j, k) spans origin + [i, i+1) x grid_m (and so on).
struct LatticeDef {
  Vec3 origin_m = Vec3::Zero();
  CellCoord size = {0, 0, 0};
  double grid_m = 6.0;

  [[nodiscard]] int Count() const { return size[0] * size[1] * size[2]; }
  [[nodiscard]] bool Contains(const CellCoord& c) const;
  [[nodiscard]] int Index(const CellCoord& c) const { return c[0] + size[0] * (c[1] + size[1] * c[2]); }
  [[nodiscard]] CellCoord Coord(int index) const;
  [[nodiscard]] Vec3 Centre(int index) const;
  // The cell holding p, or none outside the lattice.
  [[nodiscard]] std::optional<int> CellOf(const Vec3& p_m) const;
  // The cell holding p, clamped into the lattice.
  [[nodiscard]] int NearestCell(const Vec3& p_m) const;
  bool operator==(const LatticeDef& other) const = default;
};

// The axis-aligned world box: every box corner and every point, grown by margin_m; its floor is
// floor_z_m. Cut into whole cells of grid_m (rounded up, at least one per axis).
LatticeDef MakeLattice(const std::vector<OrientedBox>& boxes, const std::vector<Vec3>& points, double grid_m,
                       double margin_m, double floor_z_m);

// The six face directions in the viewpoint-normal priority order: +x, +y, +z, -z, -y, -x.
const std::array<CellCoord, 6>& FaceDirections();

struct Viewpoint {
  int cell = 0;
  Vec3 position_m = Vec3::Zero();  // the cell's centre
  Vec3 normal = Vec3::UnitX();     // surface cell -> viewpoint, an axis direction
};

// Viewpoints of the surface cells (blocked cells whose centre is inside a box): each free face
// neighbour, once, with the normal of the first direction (priority order) that reaches it. Sorted by
// cell index.
std::vector<Viewpoint> SurfaceViewpoints(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked,
                                         const std::vector<OrientedBox>& boxes);

// The planning overlay: `blocked`, plus each other drone's nearest cell and its face neighbours, then
// every cell left with <= 2 open edges (counted on the lattice after the drones' cells, in one pass;
// ours: not when `dead_ends` is false).
std::vector<std::uint8_t> Overlay(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked,
                                  const std::vector<Vec3>& others_m, bool dead_ends = true);

// Round-robin greedy nearest neighbour: in order, each drone takes the untaken viewpoint nearest (in a
// straight line) to its last one (first: its position), until every viewpoint is taken. Per drone, the
// indices into `viewpoints` in flying order.
std::vector<std::vector<std::size_t>> RoundRobinSplit(const std::vector<Viewpoint>& viewpoints,
                                                      const std::vector<Vec3>& starts_m);

// Breadth-first (Dijkstra with unit edges) on the free cells of `blocked` from `start` (entered even if
// blocked) to `goal`: the second cell of a shortest path (the goal itself when adjacent, `start` when
// start == goal), or none when the goal is blocked or cut off. Ties go to the lowest cell index.
std::optional<int> NextCell(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked, int start, int goal);

// The free cell reachable from `start` (as NextCell) whose centre is nearest the goal's (ties: the lowest
// index); `start` itself when nothing reachable is nearer.
// The number of face steps of a shortest path from `start` to `goal` through cells not `blocked` (the
// two ends may be); none when there is no path.
std::optional<int> PathSteps(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked, int start, int goal);
int NearestReachableCell(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked, int start, int goal);

}  // namespace si::cyclops
