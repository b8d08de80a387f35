#pragma once
// The Marina Bay Sands-like layout shared by `towers` and `towers-dense`, so that their missions
// compare: where the three towers stand and how they turn, the plain solids whose boxes both use, and
// the mbs site (GCS, spawns, ground). Internal to src/scenario/builtin.
//
// Interpretation of "three towers about 25 x 15 x 46 m joined by a 115 x 25 m deck on top at 55-60 m":
// each tower is a 15 x 25 x 46 m slab (15 m along the row before its yaw) topped by a narrower
// 9 x 16 m core that rises from the slab roof to the deck's underside. The slab roofs are terraces
// 9 m below the deck, and the cores keep the rotated towers under the deck's 25 m width (a rotated
// slab is ~29 m across). The deck spans 115 m along x and cantilevers ~17 m past the outer towers.

#include <array>
#include <vector>

#include "scenario/builtin/solids.h"

namespace si::builtin::mbs {

inline constexpr double kTimeLimit_s = 1800.0;
inline constexpr double kRDes_mm_per_px = 2.0;

// Building placement: north-east of the spawn area (spawns lie within x -2..58, y -13..25), so the
// nearest spawn is 38 m from the building and every spawn sees the GCS across open ground.
inline constexpr double kCentreX_m = 75.0;
inline constexpr double kCentreY_m = 50.0;
inline constexpr double kTowerPitchX_m = 28.0;                             // between tower centres
inline constexpr std::array<double, 3> kTowerYawDeg = {18.0, 25.0, 32.0};  // each tower its own angle

inline constexpr double kSlabLength_m = 15.0;  // tower frame x (along the row at yaw 0)
inline constexpr double kSlabWidth_m = 25.0;   // tower frame y
inline constexpr double kSlabHeight_m = 46.0;
inline constexpr double kCoreLength_m = 9.0;
inline constexpr double kCoreWidth_m = 16.0;

inline constexpr double kDeckLength_m = 115.0;
inline constexpr double kDeckWidth_m = 25.0;
inline constexpr double kDeckBottom_m = 55.0;
inline constexpr double kDeckTop_m = 60.0;

// Joined solids overlap by this much rather than touch, so that no two faces coincide.
inline constexpr double kEmbed_m = 0.5;
// Spacing of the interest-point grid: ~4,000 points over the ~19,800 m² inside the boxes of `towers`.
inline constexpr double kDefaultPointSpacing_m = 2.2;

// Tower `index` (0..2, west to east): its foot centre at ground level and its frame (x along the
// slab's 15 m side, z up).
struct TowerPlacement {
  Vec3 foot_m;
  Mat3 R_world_tower;
};
TowerPlacement PlaceTower(std::size_t index);

// A tower's plain slab and core, in that order.
std::array<Part, 2> PlainTower(const TowerPlacement& tower);
// The plain deck, axis-aligned, centred over the middle tower.
Part PlainDeck();

struct Layout {
  std::vector<Part> parts;
  std::vector<OrientedBox> boxes;
};
// The plain solids (slab and core of each tower, then the deck) and the four boxes: one per tower in
// its frame, then one around the deck; each 2 m larger than the plain solids it holds.
Layout PlainLayout();

// Sets the GCS and the five mbs spawns and appends the ground under `structure_bounds` and them.
void PlaceOnSite(ScenarioSpec& spec, const Aabb& structure_bounds);

}  // namespace si::builtin::mbs
