// `random:<seed>`: a site nobody tuned for, drawn from a seed (issue 25 §2 measured what CARIC's
// sites have and the old draw lacked). One to three groups stand north of the spawn row, each of one
// kind (random_parts.cpp: lattice tower, deck on columns, slanted block and tank, courtyard, towers
// facing each other, a deck over towers, a dense lattice, a cluster of towers), side by side with gaps of 8–25 m or so
// close that their boxes overlap, each in one to three boxes. Per seed, independently: the spawns
// stand in a tight cluster (some 1.3–1.5 m apart) or 4–8 m apart; a canopy stands over them (its box
// overhead, its sides open); clutter stands outside the boxes (a shed or a machine in front of a
// spawn, fences, footings, low walls); neighbouring buildings stand beside and behind the groups; the
// site is big (footprints ×1.8–2.6) and/or the time limit short (120–240 s instead of 300 s); members
// are round and curved parts finely tessellated (20k+ triangles); and the whole site is moved
// 250–700 m from the origin and turned by an arbitrary yaw. The draw is a splitmix64 stream of the
// seed: the same seed gives the same scenario on every machine.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/builtin/random_parts.h"
#include "scenario/site_measures.h"

namespace si::builtin {
namespace {

using random_site::Draw;
using random_site::Moved;
using random_site::Pieces;
using random_site::Yaw;

constexpr double kPointSpacing_m = 1.0;
constexpr double kClearOfStands_m = 3.5;  // clutter keeps this far from spawns and the GCS

struct Flags {
  bool tight, canopy, clutter, big, short_limit, fine, overlap, far, neighbours;
};

Flags DrawFlags(Draw& d) {
  Flags f{};
  f.tight = d.Chance(0.55);
  f.canopy = d.Chance(0.5);
  f.clutter = d.Chance(0.65);
  f.big = d.Chance(0.45);
  f.short_limit = d.Chance(0.45);
  f.fine = d.Chance(0.4);
  f.overlap = d.Chance(0.4);
  f.far = d.Chance(0.35);
  f.neighbours = d.Chance(0.95);
  return f;
}

// The spawn row's x positions, west to east: some gaps 1.3–1.5 m in a tight cluster (bodies of radius
// 0.63 m collide at 1.26 m between centres), else 4–8 m.
std::vector<double> SpawnRow(Draw& d, bool tight) {
  std::vector<double> xs = {0.0};
  const int tight_gap = d.Integer(0, 3);
  for (int k = 0; k < 4; ++k) {
    const bool close = tight && (k == tight_gap || d.Chance(0.5));
    xs.push_back(xs.back() + (close ? d.Uniform(1.3, 1.5) : tight ? d.Uniform(2.0, 5.0) : d.Uniform(4.0, 8.0)));
  }
  const double mid = 0.5 * xs.back();
  for (double& x : xs) x -= mid;
  return xs;
}

Aabb Bounds(const std::vector<Part>& parts) {
  Aabb b;
  for (const auto& p : parts) {
    b.Extend(p.solid.bounds().min_m);
    b.Extend(p.solid.bounds().max_m);
  }
  return b;
}

void Append(Pieces& site, const Pieces& more, const Mat3& R, const Vec3& t) {
  for (const auto& p : more.parts) site.parts.push_back(Part{Moved(p.solid, R, t), p.inspectable});
  for (const auto& b : more.boxes) site.boxes.push_back(Moved(b, R, t));
}

// The groups side by side north of front_y, centred on x = 0.
std::vector<Aabb> PlaceGroups(Draw& d, const Flags& f, double front_y, Pieces& site) {
  const int n = f.big ? d.Integer(2, 3) : d.Integer(1, 3);
  std::vector<Pieces> groups;
  std::vector<Aabb> extents;
  bool heavy = false;
  for (int g = 0; g < n; ++g) {
    random_site::Style style{f.big ? d.Uniform(1.8, 2.6) : 1.0, f.fine, f.overlap};
    int kind = d.Integer(0, random_site::kGroupKinds - 1);
    if (f.fine && !heavy && g == n - 1) kind = 6;
    if (f.big && g == 0 && kind < 4)
      kind = 7;  // a big site has a cluster or a large group at least  // a heavy site has a dense lattice at least
    heavy = heavy || kind == 6;
    Pieces raw = random_site::DrawGroup(d, kind, style);
    Pieces turned;
    Append(turned, raw, Yaw(d.Chance(0.5) ? d.Uniform(-0.4, 0.4) : 0.0), Vec3::Zero());
    extents.push_back(Bounds(turned.parts));
    groups.push_back(std::move(turned));
  }
  std::vector<double> gaps;
  double width = 0.0;
  for (int g = 0; g < n; ++g) {
    width += extents[g].max_m.x() - extents[g].min_m.x();
    gaps.push_back(f.overlap ? d.Uniform(1.0, 2.5) : d.Uniform(8.0, 18.0));
    if (g + 1 < n) width += gaps.back();
  }
  double x = -0.5 * width;
  std::vector<Aabb> placed;
  for (int g = 0; g < n; ++g) {
    const Vec3 t(x - extents[g].min_m.x(), front_y + d.Uniform(0.0, 8.0) - extents[g].min_m.y(), 0.0);
    Append(site, groups[g], Mat3::Identity(), t);
    placed.push_back(Aabb{extents[g].min_m + t, extents[g].max_m + t});
    x += extents[g].max_m.x() - extents[g].min_m.x() + gaps[g];
  }
  return placed;
}

// The footprint of solids as a box with yaw `yaw` (for the placement checks).
OrientedBox Footprint(const std::vector<Frustum>& solids, double yaw) {
  std::vector<Part> parts;
  for (const auto& s : solids) parts.push_back(Part{s, false});
  return EnclosingBox(parts, Yaw(yaw), 0.0);
}

// Adds the solids (not inspectable) if their footprint overlaps no box and keeps clear of the stands.
bool TryPlace(const std::vector<Frustum>& solids, double yaw, const std::vector<Vec3>& stands, Pieces& site) {
  OrientedBox foot = Footprint(solids, yaw);
  for (const auto& box : site.boxes) {
    if (BoxesOverlap(box, foot, -0.5)) return false;
  }
  for (const Vec3& s : stands) {
    const Vec3 q = foot.ToBox(s);
    const double dx = std::max(0.0, std::abs(q.x()) - 0.5 * foot.size_m.x());
    const double dy = std::max(0.0, std::abs(q.y()) - 0.5 * foot.size_m.y());
    if (std::hypot(dx, dy) < kClearOfStands_m) return false;
  }
  for (const auto& s : solids) site.Add(s, false);
  return true;
}

// Buildings along three or four sides of each group (west, north, east, south), 4–13 m from it,
// as long as that side and about as tall: they hide the group's faces as CARIC's surroundings do.
void PlaceNeighbours(Draw& d, const Flags& f, const std::vector<Aabb>& groups, const std::vector<Vec3>& stands,
                     Pieces& site) {
  for (const Aabb& g : groups) {
    const int sides = d.Integer(3, 4);
    const int first = d.Integer(0, 3);
    const Vec3 mid = 0.5 * (g.min_m + g.max_m);
    for (int k = 0; k < sides; ++k) {
      const int side = (first + k) % 4;  // west, north, east, south
      const bool along_x = side % 2 == 1;
      const double length = (along_x ? g.max_m.x() - g.min_m.x() : g.max_m.y() - g.min_m.y()) * d.Uniform(1.0, 1.4);
      const double reach = d.Uniform(4.0, 10.0) + 5.0;  // to the neighbour's centre line (depth 4–10 m)
      const Vec3 at = side == 0   ? Vec3(g.min_m.x() - reach, mid.y(), 0)
                      : side == 1 ? Vec3(mid.x(), g.max_m.y() + reach, 0)
                      : side == 2 ? Vec3(g.max_m.x() + reach, mid.y(), 0)
                                  : Vec3(mid.x(), g.min_m.y() - reach, 0);
      const double height = std::max(8.0, g.max_m.z() * d.Uniform(1.0, 1.3));
      TryPlace(random_site::DrawNeighbour(d, at, length, along_x, height, f.fine), 0.0, stands, site);
    }
  }
}

// A shed or a machine in front of a spawn (it hides a box from there), then a few more things.
void PlaceClutter(Draw& d, double front_y, const std::vector<Vec3>& stands, Pieces& site) {
  const Aabb all = Bounds(site.parts);
  const int n = d.Integer(3, 8);
  for (int k = 0; k <= n; ++k) {
    for (int attempt = 0; attempt < 10; ++attempt) {
      const Vec3& s = stands[static_cast<std::size_t>(d.Integer(1, static_cast<int>(stands.size()) - 1))];
      const Vec3 at =
          k == 0 ? Vec3(s.x() + d.Uniform(-2.0, 2.0), s.y() + d.Uniform(6.0, 12.0), 0.0)
                 : Vec3(d.Uniform(all.min_m.x() - 12.0, all.max_m.x() + 12.0), d.Uniform(-20.0, front_y + 10.0), 0.0);
      const double yaw = d.Uniform(0.0, kPi);
      const auto solids = random_site::DrawClutter(d, k == 0 ? 2 * d.Integer(0, 1) : d.Integer(0, 4), at, yaw);
      if (TryPlace(solids, yaw, stands, site)) break;
    }
  }
}

}  // namespace

ScenarioSpec MakeRandomScenario(std::uint64_t seed, double point_spacing_m) {
  Draw d(seed);
  const Flags f = DrawFlags(d);
  const double limit = f.short_limit ? 10.0 * std::round(d.Uniform(12.0, 24.0)) : 300.0;
  ScenarioSpec spec = BuiltinSpec("random:" + std::to_string(seed), limit, 1.5);
  const std::vector<double> xs = SpawnRow(d, f.tight);
  const Vec3 gcs(xs.front() - d.Uniform(3.0, 8.0), d.Uniform(-2.0, 2.0), kSpawnHeight_m);
  std::vector<Vec3> stands = {gcs};
  for (double x : xs) stands.emplace_back(x, 0.0, kSpawnHeight_m);
  Pieces site;
  double front_y = d.Uniform(14.0, 26.0);
  if (f.canopy) {
    Append(site, random_site::DrawCanopy(d, gcs.x(), xs.back(), f.fine), Mat3::Identity(), Vec3::Zero());
    const OrientedBox& roof = site.boxes.back();
    front_y = roof.center_m.y() + 0.5 * roof.size_m.y() + d.Uniform(6.0, 12.0);
  }
  const std::vector<Aabb> groups = PlaceGroups(d, f, front_y, site);
  if (f.neighbours) PlaceNeighbours(d, f, groups, stands, site);
  if (f.clutter) PlaceClutter(d, front_y, stands, site);
  // The whole site far from the origin and turned, or where it was drawn.
  const double yaw = f.far ? d.Uniform(0.0, 2.0 * kPi) : 0.0;
  const double bearing = d.Uniform(0.0, 2.0 * kPi);
  Vec3 t = Vec3::Zero();
  if (f.far) t = d.Uniform(250.0, 700.0) * Vec3(std::cos(bearing), std::sin(bearing), 0.0);
  Pieces world;
  Append(world, site, Yaw(yaw), t);
  for (Vec3& s : stands) s = Yaw(yaw) * s + t;
  Structure structure =
      AssembleStructure(world.parts, world.boxes, point_spacing_m > 0.0 ? point_spacing_m : kPointSpacing_m);
  spec.mesh = std::move(structure.mesh);
  spec.interest_points = std::move(structure.interest_points);
  spec.boxes = std::move(world.boxes);
  Aabb ground = Bounds(world.parts);
  for (const Vec3& s : stands) ground.Extend(s);
  AppendGroundQuad(spec.mesh, ground.min_m.x() - 30.0, ground.min_m.y() - 30.0, ground.max_m.x() + 30.0,
                   ground.max_m.y() + 30.0);
  spec.gcs_position_m = stands[0];
  const char* names[] = {"jurong", "raffles", "sentosa", "changi", "nanyang"};
  for (int k = 0; k < 5; ++k) {
    spec.vehicles.push_back(GroundSpawn(names[k], k < 2 ? Role::kExplorer : Role::kPhotographer,
                                        stands[static_cast<std::size_t>(k) + 1].x(),
                                        stands[static_cast<std::size_t>(k) + 1].y()));
  }
  return spec;
}

}  // namespace si::builtin
