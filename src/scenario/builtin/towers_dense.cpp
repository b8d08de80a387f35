// `towers-dense`: `towers` at the size of CARIC's mbs mesh (67,956 triangles), for speed benchmarks.
// The same boxes, GCS, spawns, ground, time limit and camera as `towers` (towers_layout.h), so that
// missions compare, with real geometric detail on the structure: each slab's glass is set back behind
// a curtain wall (mullion fins, floor bands, sills and sunshade blades; facade.h) between corner
// piers; fins stand on the cores; columns carry the deck over the terraces; the deck has a coffered
// underside, fascia fins, a paneled top, parapets and rooftop equipment (sky_deck.h). The detail
// keeps within the plain solids' 2 m box margins. Interest points lie on the glass, piers, terraces,
// cores, columns, deck and equipment, where the trim leaves them visible, sampled as in `towers`.

#include <array>
#include <cmath>

#include "scenario/builtin/facade.h"
#include "scenario/builtin/sky_deck.h"
#include "scenario/builtin/solids.h"
#include "scenario/builtin/towers_layout.h"

namespace si::builtin {
namespace {

constexpr double kHalfLength_m = 0.5 * mbs::kSlabLength_m;  // tower frame x
constexpr double kHalfWidth_m = 0.5 * mbs::kSlabWidth_m;    // tower frame y

// Corner piers: square posts at the slab's corners, reaching kPierInset_m in from each face and
// standing kPierOutset_m proud of it (beyond all trim), up past the crown.
constexpr double kPierInset_m = 0.7;
constexpr double kPierOutset_m = 0.3;
constexpr double kPierTop_m = 46.8;

// The curtain walls. The two pairs of facade sides meet at the corners, so their bands, crowns and
// band ends differ: the long sides' (±x) bands run into the piers, the short sides' (±y) stop inside
// the long sides' bands.
constexpr int kFloors = 14;
constexpr double kBay_m = 1.25;
constexpr double kMullionTop_m = 46.3;  // inside the crowns
constexpr CurtainWall Wall(double band_half_height_m, double band_end_m, Span crown_z) {
  return {kFloors, mbs::kSlabHeight_m, kPierInset_m, kBay_m, band_half_height_m, band_end_m, crown_z, kMullionTop_m};
}
constexpr CurtainWall kLongWall = Wall(0.2, kHalfWidth_m + 0.05, {45.6, 46.6});
constexpr CurtainWall kShortWall = Wall(0.16, kHalfLength_m - 0.5 * kBandBack_m, {45.65, 46.55});

// Fins on the core's faces, from inside the slab's roof into the deck.
constexpr double kCoreFinPitch_m = 1.6;
constexpr double kCoreFinWidth_m = 0.15;
constexpr Span kCoreFinDepth{-0.2, 0.35};  // outward from the core's face
constexpr Span kCoreFinZ{45.8, 55.45};

// Octagonal columns on the terraces beside the core's ends, from inside the slab into the deck.
constexpr std::array<double, 3> kColumnX = {-4.5, 0.0, 4.5};
constexpr double kColumnY_m = 10.25;  // and mirrored
constexpr double kColumnRadius_m = 0.35;
constexpr int kColumnSides = 8;
constexpr Span kColumnZ{45.7, 55.7};

// A vertical face of a tower-frame rectangle: the outward axis (±x or ±y) and the face's distance
// from the tower's axis and length.
struct SideFace {
  Vec3 out_tower;
  double distance_m;
  double length_m;
};
std::array<SideFace, 4> SidesOf(double half_x_m, double half_y_m) {
  return {SideFace{Vec3::UnitX(), half_x_m, 2.0 * half_y_m}, SideFace{-Vec3::UnitX(), half_x_m, 2.0 * half_y_m},
          SideFace{Vec3::UnitY(), half_y_m, 2.0 * half_x_m}, SideFace{-Vec3::UnitY(), half_y_m, 2.0 * half_x_m}};
}

FacadePlane FacadeOf(const mbs::TowerPlacement& tower, const SideFace& side) {
  const Vec3 out = tower.R_world_tower * side.out_tower;
  return {tower.foot_m + side.distance_m * out, out, side.length_m};
}

void AddSlab(const mbs::TowerPlacement& tower, std::vector<Part>& parts) {
  const Mat3& R = tower.R_world_tower;
  const double glass_x = kHalfLength_m - kGlassRecess_m;
  const double glass_y = kHalfWidth_m - kGlassRecess_m;
  parts.push_back({CuboidIn(tower.foot_m, R, {-glass_x, glass_x}, {-glass_y, glass_y}, {0.0, mbs::kSlabHeight_m})});
  const auto pier = [](double half_m, double sign) {
    const Span outer{half_m - kPierInset_m, half_m + kPierOutset_m};
    return sign > 0.0 ? outer : Span{-outer.hi_m, -outer.lo_m};
  };
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      parts.push_back({CuboidIn(tower.foot_m, R, pier(kHalfLength_m, sx), pier(kHalfWidth_m, sy), {0.0, kPierTop_m})});
    }
  }
  for (const SideFace& side : SidesOf(kHalfLength_m, kHalfWidth_m)) {
    AddCurtainWall(FacadeOf(tower, side), side.out_tower.x() != 0.0 ? kLongWall : kShortWall, parts);
  }
}

void AddCore(const mbs::TowerPlacement& tower, std::vector<Part>& parts) {
  parts.push_back(mbs::PlainTower(tower)[1]);
  for (const SideFace& side : SidesOf(0.5 * mbs::kCoreLength_m, 0.5 * mbs::kCoreWidth_m)) {
    const FacadePlane face = FacadeOf(tower, side);
    const Mat3 R = FacadeAxes(face);
    const int fins = static_cast<int>(std::lround(face.length_m / kCoreFinPitch_m));
    const double pitch = face.length_m / static_cast<double>(fins);
    for (int i = 0; i < fins; ++i) {
      const double u = (static_cast<double>(i) + 0.5) * pitch - 0.5 * face.length_m;
      parts.push_back(
          {CuboidIn(face.foot_m, R, {u - 0.5 * kCoreFinWidth_m, u + 0.5 * kCoreFinWidth_m}, kCoreFinDepth, kCoreFinZ),
           false});
    }
  }
}

void AddColumns(const mbs::TowerPlacement& tower, std::vector<Part>& parts) {
  const Mat3& R = tower.R_world_tower;
  for (double x : kColumnX) {
    for (double y : {-kColumnY_m, kColumnY_m}) {
      const Vec3 foot = tower.foot_m + R * Vec3(x, y, kColumnZ.lo_m);
      parts.push_back({Frustum(RegularPolygon(foot, Vec3::UnitZ(), R.col(0), kColumnRadius_m, kColumnSides),
                               Vec3(0.0, 0.0, kColumnZ.hi_m - kColumnZ.lo_m))});
    }
  }
}

// The bounds of the plain structure's mesh, as `towers` has them: the ground reaches as far.
Aabb PlainBounds(const std::vector<Part>& plain_parts) {
  TriangleMesh mesh;
  for (const auto& part : plain_parts) part.solid.AppendTo(mesh);
  return mesh.Bounds();
}

}  // namespace

ScenarioSpec MakeTowersDenseScenario(double point_spacing_m) {
  ScenarioSpec spec = BuiltinSpec("towers-dense", mbs::kTimeLimit_s, mbs::kRDes_mm_per_px);
  mbs::Layout plain = mbs::PlainLayout();
  std::vector<Part> parts;
  for (std::size_t i = 0; i < mbs::kTowerYawDeg.size(); ++i) {
    const mbs::TowerPlacement tower = mbs::PlaceTower(i);
    AddSlab(tower, parts);
    AddCore(tower, parts);
    AddColumns(tower, parts);
  }
  AddSkyDeck(parts);

  Structure structure =
      AssembleStructure(parts, plain.boxes, point_spacing_m > 0.0 ? point_spacing_m : mbs::kDefaultPointSpacing_m);
  spec.mesh = std::move(structure.mesh);
  spec.interest_points = std::move(structure.interest_points);
  spec.boxes = std::move(plain.boxes);
  mbs::PlaceOnSite(spec, PlainBounds(plain.parts));
  return spec;
}

}  // namespace si::builtin
