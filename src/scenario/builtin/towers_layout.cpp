#include "scenario/builtin/towers_layout.h"

namespace si::builtin::mbs {
namespace {

// CARIC-like boxes: slightly larger than the parts they hold.
constexpr double kBoxMargin_m = 2.0;
// The ground surface reaches this far beyond the spawns and the building.
constexpr double kGroundMargin_m = 40.0;

}  // namespace

TowerPlacement PlaceTower(std::size_t index) {
  const double centre_x = kCentreX_m + (static_cast<double>(index) - 1.0) * kTowerPitchX_m;
  return {Vec3(centre_x, kCentreY_m, 0.0), RotationZ(DegToRad(kTowerYawDeg.at(index)))};
}

std::array<Part, 2> PlainTower(const TowerPlacement& tower) {
  const Mat3& R = tower.R_world_tower;
  const Vec3& centre = tower.foot_m;
  const double core_bottom = kSlabHeight_m - kEmbed_m;
  const double core_top = kDeckBottom_m + kEmbed_m;
  return {Part{Frustum::Cuboid(centre + Vec3(0.0, 0.0, 0.5 * kSlabHeight_m),
                               Vec3(kSlabLength_m, kSlabWidth_m, kSlabHeight_m), R)},
          Part{Frustum::Cuboid(centre + Vec3(0.0, 0.0, 0.5 * (core_bottom + core_top)),
                               Vec3(kCoreLength_m, kCoreWidth_m, core_top - core_bottom), R)}};
}

Part PlainDeck() {
  return Part{Frustum::Cuboid(Vec3(kCentreX_m, kCentreY_m, 0.5 * (kDeckBottom_m + kDeckTop_m)),
                              Vec3(kDeckLength_m, kDeckWidth_m, kDeckTop_m - kDeckBottom_m))};
}

Layout PlainLayout() {
  Layout layout;
  for (std::size_t i = 0; i < kTowerYawDeg.size(); ++i) {
    const TowerPlacement placement = PlaceTower(i);
    const auto tower = PlainTower(placement);
    layout.boxes.push_back(EnclosingBox(tower, placement.R_world_tower, kBoxMargin_m));
    layout.parts.insert(layout.parts.end(), tower.begin(), tower.end());
  }
  layout.parts.push_back(PlainDeck());
  layout.boxes.push_back(EnclosingBox(std::span(layout.parts).last(1), Mat3::Identity(), kBoxMargin_m));
  return layout;
}

void PlaceOnSite(ScenarioSpec& spec, const Aabb& structure_bounds) {
  // The mbs spawn layout (docs/caric-rules.md §13).
  spec.gcs_position_m = GroundStation(-2.0, 8.0);
  spec.vehicles = {GroundSpawn("jurong", Role::kExplorer, 0.0, 5.0), GroundSpawn("raffles", Role::kExplorer, 31.0, 0.0),
                   GroundSpawn("sentosa", Role::kPhotographer, 58.0, -13.0),
                   GroundSpawn("changi", Role::kPhotographer, 0.0, 4.0),
                   GroundSpawn("nanyang", Role::kPhotographer, -2.0, 25.0)};

  // Ground under the building and the spawns, as the mbs mesh carries one.
  Aabb area = structure_bounds;
  area.Extend(spec.gcs_position_m);
  for (const auto& vehicle : spec.vehicles) area.Extend(vehicle.position_m);
  AppendGroundQuad(spec.mesh, area.min_m.x() - kGroundMargin_m, area.min_m.y() - kGroundMargin_m,
                   area.max_m.x() + kGroundMargin_m, area.max_m.y() + kGroundMargin_m);
}

}  // namespace si::builtin::mbs
