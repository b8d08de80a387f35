// `hangar`: an airliner parked on its landing gear in front of an open hangar, in the CARIC hangar
// spawn layout. The aircraft (70 m long, 6 m fuselage, 60 m wing span, fin top 20 m above the
// ground) carries the interest points; the hangar (walls and roof, open towards the aircraft) and the
// landing gear are obstacles only. Boxes: fuselage, each wing (with its engine), tail.

#include <vector>

#include "scenario/builtin/solids.h"

namespace si::builtin {
namespace {

// The aircraft points its nose to -x along the line y = kAxisY, north of the spawns (spawns lie
// within x -17..16, y -35..11; the nose, the nearest part, is 37 m from the nearest spawn).
constexpr double kAxisY_m = 45.0;
constexpr double kAxisZ_m = 5.0;  // fuselage axis height: belly 2 m above the ground
constexpr double kFuselageRadius_m = 3.0;
constexpr int kFuselageSides = 16;
constexpr double kBarrelStartX_m = 14.0;
constexpr double kBarrelEndX_m = 61.0;
// Cones start this far inside the barrel, so that their base rings meet its skin without coinciding
// faces.
constexpr double kConeEmbed_m = 0.5;
constexpr double kNoseTipX_m = 5.0;
constexpr double kNoseDropZ_m = -0.5;
constexpr double kNoseTipScale = 0.15;
constexpr double kTailTipX_m = 75.0;
constexpr double kTailRiseZ_m = 1.5;  // the tail cone sweeps up towards the fin
constexpr double kTailTipScale = 0.2;

// A tapered lifting surface: a hexagonal aerofoil at the root (inside the fuselage) and its copy
// scaled by tip_scale and moved by the tip offset. Lateral values are for the +y side; the -y side
// mirrors them.
struct SurfaceLayout {
  double leading_edge_x_m;
  double root_y_m;  // root plane from the fuselage axis
  double root_z_m;
  double chord_m;
  double thickness_m;
  double tip_dx_m;  // sweep
  double tip_dy_m;  // span
  double tip_dz_m;  // dihedral (wings, stabilisers) or height (fin)
  double tip_scale;
};
constexpr SurfaceLayout kWing{28.0, 0.5, 3.5, 12.0, 1.2, 12.0, 29.5, 2.0, 0.3};
constexpr SurfaceLayout kStabiliser{64.5, 0.3, 6.0, 6.0, 0.5, 5.0, 10.5, 1.0, 0.4};
constexpr SurfaceLayout kFin{61.5, 0.0, 6.8, 10.0, 0.8, 7.0, 0.0, 13.2, 0.45};  // top at 20 m

// Engines hang under the wings on pylons; spanwise position from the fuselage axis.
constexpr double kEngineY_m = 10.0;
constexpr double kEngineFrontX_m = 27.0;
constexpr double kEngineLength_m = 5.5;
constexpr double kEngineAxisZ_m = 2.4;
constexpr double kEngineRadius_m = 1.25;
constexpr int kEngineSides = 12;
constexpr double kEngineTailScale = 0.85;
Vec3 PylonSize() { return {6.0, 0.6, 0.7}; }
constexpr double kPylonCentreX_m = 33.0;
constexpr double kPylonCentreZ_m = 3.65;  // from the engine's top into the wing's underside

// Landing gear (obstacles): a strut into the belly or wing on a wheel block resting on the ground.
constexpr double kNoseGearX_m = 16.0;
constexpr double kMainGearX_m = 36.0;
constexpr double kMainGearY_m = 4.5;  // from the axis
constexpr double kStrutSection_m = 0.4;
constexpr double kStrutFootZ_m = 0.8;       // inside the wheel block
constexpr double kNoseStrutHeadZ_m = 2.6;   // inside the belly
constexpr double kMainStrutHeadZ_m = 3.6;   // inside the wing
Vec3 NoseWheelsSize() { return {1.2, 1.0, 1.1}; }
Vec3 MainWheelsSize() { return {1.6, 1.2, 1.1}; }

// The hangar behind the aircraft: open front at y = kHangarFrontY, 90 x 65 x 25 m.
constexpr double kHangarMinX_m = -5.0;
constexpr double kHangarMaxX_m = 85.0;
constexpr double kHangarFrontY_m = 85.0;
constexpr double kHangarBackY_m = 150.0;
constexpr double kHangarHeight_m = 25.0;
constexpr double kWallThickness_m = 0.5;
constexpr double kRoofOverhang_m = 0.3;  // the roof overlaps the walls' tops; no faces coincide
constexpr double kBackWallInset_m = 0.2;  // into the side walls, in from the back
constexpr double kBackWallDrop_m = 0.1;   // its top below the side walls' tops

constexpr double kHangarBoxMargin_m = 1.5;
// Spacing of the interest-point grid: ~1,600 points over the aircraft's ~2,400 m² inside the boxes.
constexpr double kDefaultPointSpacing_m = 1.25;

// A convex hexagonal aerofoil: leading edge at `leading_edge`, chord along +x, thickness along
// `thickness_axis`.
std::vector<Vec3> Aerofoil(const Vec3& leading_edge, double chord_m, double thickness_m, const Vec3& thickness_axis) {
  const Vec3 x = Vec3::UnitX();
  const Vec3 t = 0.5 * thickness_m * thickness_axis;
  return {leading_edge,
          leading_edge + 0.15 * chord_m * x + t,
          leading_edge + 0.6 * chord_m * x + t,
          leading_edge + chord_m * x,
          leading_edge + 0.6 * chord_m * x - t,
          leading_edge + 0.15 * chord_m * x - t};
}

// A lifting surface on one side (side = +1: +y), its aerofoil thickness along thickness_axis.
Part LiftingSurface(const SurfaceLayout& s, double side, const Vec3& thickness_axis) {
  const Vec3 root(s.leading_edge_x_m, kAxisY_m + side * s.root_y_m, s.root_z_m);
  return {Frustum(Aerofoil(root, s.chord_m, s.thickness_m, thickness_axis),
                  Vec3(s.tip_dx_m, side * s.tip_dy_m, s.tip_dz_m), s.tip_scale)};
}

// Nose cone, barrel, tail cone.
void AddFuselage(std::vector<Part>& parts) {
  const auto ring = [](double x) {
    return RegularPolygon(Vec3(x, kAxisY_m, kAxisZ_m), Vec3::UnitX(), Vec3::UnitZ(), kFuselageRadius_m,
                          kFuselageSides);
  };
  const double nose_base = kBarrelStartX_m + kConeEmbed_m;
  const double tail_base = kBarrelEndX_m - kConeEmbed_m;
  parts.push_back({Frustum(ring(nose_base), Vec3(kNoseTipX_m - nose_base, 0, kNoseDropZ_m), kNoseTipScale)});
  parts.push_back({Frustum(ring(kBarrelStartX_m), Vec3(kBarrelEndX_m - kBarrelStartX_m, 0, 0))});
  parts.push_back({Frustum(ring(tail_base), Vec3(kTailTipX_m - tail_base, 0, kTailRiseZ_m), kTailTipScale)});
}

// Engine nacelle and pylon on one side.
void AddEngine(std::vector<Part>& parts, double side) {
  const double y = kAxisY_m + side * kEngineY_m;
  parts.push_back({Frustum(RegularPolygon(Vec3(kEngineFrontX_m, y, kEngineAxisZ_m), Vec3::UnitX(), Vec3::UnitZ(),
                                          kEngineRadius_m, kEngineSides),
                           Vec3(kEngineLength_m, 0, 0), kEngineTailScale)});
  parts.push_back({Frustum::Cuboid(Vec3(kPylonCentreX_m, y, kPylonCentreZ_m), PylonSize())});
}

// A wheel block on the ground and its strut up to head_z.
void AddGearLeg(std::vector<Part>& parts, double x, double y, double head_z, const Vec3& wheels) {
  parts.push_back({Frustum::Cuboid(Vec3(x, y, 0.5 * wheels.z()), wheels), false});
  parts.push_back(
      {Frustum::Beam(Vec3(x, y, kStrutFootZ_m), Vec3(x, y, head_z), kStrutSection_m, kStrutSection_m, Vec3::UnitX()),
       false});
}

// Side walls, back wall (between the side walls) and roof (over all of them).
void AddHangar(std::vector<Part>& parts) {
  // Wall tops end inside the roof slab, the back wall's lower than the side walls' so that the tops
  // do not coincide where the walls overlap.
  const double wall_height = kHangarHeight_m - 0.5 * kWallThickness_m;
  const double back_wall_height = wall_height - kBackWallDrop_m;
  const double depth = kHangarBackY_m - kHangarFrontY_m;
  const double mid_y = 0.5 * (kHangarFrontY_m + kHangarBackY_m);
  for (double x : {kHangarMinX_m + 0.5 * kWallThickness_m, kHangarMaxX_m - 0.5 * kWallThickness_m}) {
    parts.push_back(
        {Frustum::Cuboid(Vec3(x, mid_y, 0.5 * wall_height), Vec3(kWallThickness_m, depth, wall_height)), false});
  }
  const double inner_width = kHangarMaxX_m - kHangarMinX_m - 2.0 * (kWallThickness_m - kBackWallInset_m);
  parts.push_back({Frustum::Cuboid(Vec3(0.5 * (kHangarMinX_m + kHangarMaxX_m),
                                        kHangarBackY_m - kBackWallInset_m - 0.5 * kWallThickness_m,
                                        0.5 * back_wall_height),
                                   Vec3(inner_width, kWallThickness_m, back_wall_height)),
                   false});
  parts.push_back({Frustum::Cuboid(Vec3(0.5 * (kHangarMinX_m + kHangarMaxX_m), mid_y,
                                        kHangarHeight_m - 0.5 * kWallThickness_m),
                                   Vec3(kHangarMaxX_m - kHangarMinX_m + 2.0 * kRoofOverhang_m,
                                        depth + 2.0 * kRoofOverhang_m, kWallThickness_m)),
                   false});
}

}  // namespace

ScenarioSpec MakeHangarScenario(double point_spacing_m) {
  ScenarioSpec spec = BuiltinSpec("hangar", 180.0, 1.0);
  std::vector<Part> parts;
  std::vector<OrientedBox> boxes;
  const Mat3 I = Mat3::Identity();

  AddFuselage(parts);
  boxes.push_back(EnclosingBox(parts, I, kHangarBoxMargin_m));
  for (double side : {-1.0, 1.0}) {
    const std::size_t first = parts.size();
    parts.push_back(LiftingSurface(kWing, side, Vec3::UnitZ()));
    AddEngine(parts, side);
    boxes.push_back(EnclosingBox(std::span(parts).subspan(first), I, kHangarBoxMargin_m));
  }
  const std::size_t tail_first = parts.size();
  parts.push_back(LiftingSurface(kFin, 1.0, Vec3::UnitY()));
  for (double side : {-1.0, 1.0}) parts.push_back(LiftingSurface(kStabiliser, side, Vec3::UnitZ()));
  boxes.push_back(EnclosingBox(std::span(parts).subspan(tail_first), I, kHangarBoxMargin_m));

  AddGearLeg(parts, kNoseGearX_m, kAxisY_m, kNoseStrutHeadZ_m, NoseWheelsSize());
  for (double side : {-1.0, 1.0}) {
    AddGearLeg(parts, kMainGearX_m, kAxisY_m + side * kMainGearY_m, kMainStrutHeadZ_m, MainWheelsSize());
  }
  AddHangar(parts);

  Structure structure =
      AssembleStructure(parts, boxes, point_spacing_m > 0.0 ? point_spacing_m : kDefaultPointSpacing_m);
  spec.mesh = std::move(structure.mesh);
  spec.interest_points = std::move(structure.interest_points);
  spec.boxes = std::move(boxes);

  // The hangar spawn layout (docs/caric-rules.md §13): one explorer, two photographers.
  spec.gcs_position_m = GroundStation(16.0, -28.0);
  spec.vehicles = {GroundSpawn("jurong", Role::kExplorer, -11.0, 11.0),
                   GroundSpawn("sentosa", Role::kPhotographer, -17.0, -33.0),
                   GroundSpawn("changi", Role::kPhotographer, 9.0, -35.0)};
  return spec;
}

}  // namespace si::builtin
