// `hangar`: an airliner parked on its landing gear in front of an open hangar, in the CARIC hangar
// spawn layout. The aircraft (70 m long, 6 m fuselage, 60 m wing span, fin top 20 m above the
// ground) carries the interest points; the hangar (walls and roof, open towards the aircraft) and the
// landing gear are obstacles only. Boxes: fuselage, each wing (with its engine), tail.

#include <vector>

#include "scenario/builtin/solids.h"

namespace si::builtin {
namespace {

// The aircraft points its nose to -x along the line y = kAxisY, north of the spawns (spawns lie
// within x -17..16, y -35..11; the nearer wing tip is ~25 m from them).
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

// A tapered lifting surface: a hexagonal aerofoil at the root (inside the fuselage) moved by `reach`
// to a tip scaled by tip_scale.
struct SurfaceLayout {
  double root_leading_edge_x_m;
  double root_offset_m;  // root plane from the fuselage axis (y for wings, z for the fin)
  double root_height_m;  // z of the root chord line (wings), unused by the fin
  double chord_m;
  double thickness_m;
  double sweep_m;     // tip centre behind the root centre, along x
  double span_m;      // root plane to tip plane
  double dihedral_m;  // tip rise (wings)
  double tip_scale;
};
constexpr SurfaceLayout kWing{28.0, 0.5, 3.5, 12.0, 1.2, 12.0, 29.5, 2.0, 0.3};
constexpr SurfaceLayout kStabiliser{64.5, 0.3, 6.0, 6.0, 0.5, 5.0, 10.5, 1.0, 0.4};
constexpr SurfaceLayout kFin{61.5, 6.8, 0.0, 10.0, 0.8, 7.0, 13.2, 0.0, 0.45};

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
constexpr double kBackWallInset_m = 0.2;

constexpr double kBoxMargin_m = 1.5;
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

// A wing or stabiliser on one side (side = +1: +y).
Part LiftingSurface(const SurfaceLayout& s, double side) {
  const Vec3 root(s.root_leading_edge_x_m, kAxisY_m + side * s.root_offset_m, s.root_height_m);
  return {Frustum(Aerofoil(root, s.chord_m, s.thickness_m, Vec3::UnitZ()),
                  Vec3(s.sweep_m, side * s.span_m, s.dihedral_m), s.tip_scale)};
}

Part Fin() {
  const Vec3 root(kFin.root_leading_edge_x_m, kAxisY_m, kFin.root_offset_m);
  return {Frustum(Aerofoil(root, kFin.chord_m, kFin.thickness_m, Vec3::UnitY()), Vec3(kFin.sweep_m, 0, kFin.span_m),
                  kFin.tip_scale)};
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
  const double wall_height = kHangarHeight_m - 0.5 * kWallThickness_m;  // tops inside the roof slab
  const double depth = kHangarBackY_m - kHangarFrontY_m;
  const double mid_y = 0.5 * (kHangarFrontY_m + kHangarBackY_m);
  for (double x : {kHangarMinX_m + 0.5 * kWallThickness_m, kHangarMaxX_m - 0.5 * kWallThickness_m}) {
    parts.push_back(
        {Frustum::Cuboid(Vec3(x, mid_y, 0.5 * wall_height), Vec3(kWallThickness_m, depth, wall_height)), false});
  }
  const double inner_width = kHangarMaxX_m - kHangarMinX_m - 2.0 * (kWallThickness_m - kBackWallInset_m);
  parts.push_back({Frustum::Cuboid(Vec3(0.5 * (kHangarMinX_m + kHangarMaxX_m),
                                        kHangarBackY_m - kBackWallInset_m - 0.5 * kWallThickness_m, 0.5 * wall_height),
                                   Vec3(inner_width, kWallThickness_m, wall_height)),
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
  boxes.push_back(EnclosingBox(parts, I, kBoxMargin_m));
  for (double side : {-1.0, 1.0}) {
    const std::size_t first = parts.size();
    parts.push_back(LiftingSurface(kWing, side));
    AddEngine(parts, side);
    boxes.push_back(EnclosingBox(std::span(parts).subspan(first), I, kBoxMargin_m));
  }
  const std::size_t tail_first = parts.size();
  parts.push_back(Fin());
  for (double side : {-1.0, 1.0}) parts.push_back(LiftingSurface(kStabiliser, side));
  boxes.push_back(EnclosingBox(std::span(parts).subspan(tail_first), I, kBoxMargin_m));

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

  // The hangar spawn layout (caric-benchmark.md section 7): one explorer, two photographers.
  spec.gcs_position_m = GroundStation(16.0, -28.0);
  spec.vehicles = {GroundSpawn("jurong", Role::kExplorer, -11.0, 11.0),
                   GroundSpawn("sentosa", Role::kPhotographer, -17.0, -33.0),
                   GroundSpawn("changi", Role::kPhotographer, 9.0, -35.0)};
  return spec;
}

}  // namespace si::builtin
