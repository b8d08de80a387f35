// `towers`, the default built-in scenario: a Marina Bay Sands-like building in the CARIC mbs layout.
//
// Interpretation of "three towers about 25 x 15 x 46 m joined by a 115 x 25 m deck on top at 55-60 m":
// each tower is a 15 x 25 x 46 m slab (15 m along the row before its yaw) topped by a narrower
// 9 x 16 m core that rises from the slab roof to the deck's underside. The slab roofs are terraces
// 9 m below the deck, and the cores keep the rotated towers under the deck's 25 m width (a rotated
// slab is ~29 m across). The deck spans 115 m along x and cantilevers ~17 m past the outer towers.

#include <array>

#include "scenario/builtin/solids.h"

namespace si::builtin {
namespace {

// Building placement: north-east of the spawn area (spawns lie within x -2..58, y -13..25), so the
// nearest spawn is 38 m from the building and every spawn sees the GCS across open ground.
constexpr double kCentreX_m = 75.0;
constexpr double kCentreY_m = 50.0;
constexpr double kTowerPitchX_m = 28.0;                        // between tower centres
constexpr std::array<double, 3> kTowerYawDeg = {18.0, 25.0, 32.0};  // each tower its own angle

constexpr double kSlabLength_m = 15.0;  // tower frame x (along the row at yaw 0)
constexpr double kSlabWidth_m = 25.0;   // tower frame y
constexpr double kSlabHeight_m = 46.0;
constexpr double kCoreLength_m = 9.0;
constexpr double kCoreWidth_m = 16.0;

constexpr double kDeckLength_m = 115.0;
constexpr double kDeckWidth_m = 25.0;
constexpr double kDeckBottom_m = 55.0;
constexpr double kDeckTop_m = 60.0;

// Joined solids overlap by this much rather than touch, so that no two faces coincide.
constexpr double kEmbed_m = 0.5;
// CARIC-like boxes: slightly larger than the parts they hold.
constexpr double kBoxMargin_m = 2.0;
// Spacing of the interest-point grid: ~4,000 points over the ~19,800 m² inside the boxes.
constexpr double kDefaultPointSpacing_m = 2.2;
// The ground surface reaches this far beyond the spawns and the building.
constexpr double kGroundMargin_m = 40.0;

// A tower's slab and core, in that order.
std::array<Part, 2> Tower(double centre_x_m, double yaw_rad) {
  const Mat3 R = RotationZ(yaw_rad);
  const Vec3 centre(centre_x_m, kCentreY_m, 0.0);
  const double core_bottom = kSlabHeight_m - kEmbed_m;
  const double core_top = kDeckBottom_m + kEmbed_m;
  return {Part{Frustum::Cuboid(centre + Vec3(0.0, 0.0, 0.5 * kSlabHeight_m),
                               Vec3(kSlabLength_m, kSlabWidth_m, kSlabHeight_m), R)},
          Part{Frustum::Cuboid(centre + Vec3(0.0, 0.0, 0.5 * (core_bottom + core_top)),
                               Vec3(kCoreLength_m, kCoreWidth_m, core_top - core_bottom), R)}};
}

Part Deck() {
  return Part{Frustum::Cuboid(Vec3(kCentreX_m, kCentreY_m, 0.5 * (kDeckBottom_m + kDeckTop_m)),
                              Vec3(kDeckLength_m, kDeckWidth_m, kDeckTop_m - kDeckBottom_m))};
}

}  // namespace

ScenarioSpec MakeTowersScenario(double point_spacing_m) {
  ScenarioSpec spec = BuiltinSpec("towers", 1800.0, 2.0);

  std::vector<Part> parts;
  std::vector<OrientedBox> boxes;
  for (std::size_t i = 0; i < kTowerYawDeg.size(); ++i) {
    const double yaw = DegToRad(kTowerYawDeg[i]);
    const auto tower = Tower(kCentreX_m + (static_cast<double>(i) - 1.0) * kTowerPitchX_m, yaw);
    boxes.push_back(EnclosingBox(tower, RotationZ(yaw), kBoxMargin_m));
    parts.insert(parts.end(), tower.begin(), tower.end());
  }
  parts.push_back(Deck());
  boxes.push_back(EnclosingBox(std::span(parts).last(1), Mat3::Identity(), kBoxMargin_m));

  Structure structure =
      AssembleStructure(parts, boxes, point_spacing_m > 0.0 ? point_spacing_m : kDefaultPointSpacing_m);
  spec.mesh = std::move(structure.mesh);
  spec.interest_points = std::move(structure.interest_points);
  spec.boxes = std::move(boxes);

  // The mbs spawn layout (caric-benchmark.md section 7).
  spec.gcs_position_m = GroundStation(-2.0, 8.0);
  spec.vehicles = {GroundSpawn("jurong", Role::kExplorer, 0.0, 5.0),
                   GroundSpawn("raffles", Role::kExplorer, 31.0, 0.0),
                   GroundSpawn("sentosa", Role::kPhotographer, 58.0, -13.0),
                   GroundSpawn("changi", Role::kPhotographer, 0.0, 4.0),
                   GroundSpawn("nanyang", Role::kPhotographer, -2.0, 25.0)};

  // Ground under the building and the spawns, as the mbs mesh carries one.
  Aabb area = spec.mesh.Bounds();
  area.Extend(spec.gcs_position_m);
  for (const auto& vehicle : spec.vehicles) area.Extend(vehicle.position_m);
  AppendGroundQuad(spec.mesh, area.min_m.x() - kGroundMargin_m, area.min_m.y() - kGroundMargin_m,
                   area.max_m.x() + kGroundMargin_m, area.max_m.y() + kGroundMargin_m);
  return spec;
}

}  // namespace si::builtin
