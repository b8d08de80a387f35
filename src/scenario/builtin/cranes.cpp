// `cranes`: a construction site in the CARIC crane layout. Two lattice tower cranes (60 m and 80 m
// masts) and a 50 m span gantry crane. Thin lattice members carry interest points on their faces, as
// in CARIC's crane scenario. 15 boxes: one per 20 m mast segment (the top one also holds the
// slewing unit, cab and tower head), one per jib and counter-jib, one per gantry leg frame and one
// per half of the gantry girder.

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "scenario/builtin/solids.h"

namespace si::builtin {
namespace {

// A straight rectangular lattice girder: four chords at the corners of its section and one diagonal
// brace per panel on each side face, all parallel within a face (single lacing). Braces end on the
// chord axes, inside the chords, and no two braces share a node: braces of one face lie in one
// plane, and braces meeting at a node would overlap with coinciding faces.
struct LatticeSection {
  double width_m;  // between chord axes, across the girder
  double depth_m;  // between chord axes, along the girder's "up"
  double chord_m;  // chord section side
  double brace_m;  // brace section side
  double panel_m;  // nominal panel length (adjusted to divide the girder evenly)
};
constexpr LatticeSection kMastSection{2.0, 2.0, 0.25, 0.12, 2.5};
constexpr LatticeSection kJibSection{1.6, 1.6, 0.2, 0.1, 2.5};
constexpr LatticeSection kCounterJibSection{1.6, 1.2, 0.2, 0.1, 2.5};

struct TowerCraneLayout {
  double x_m;
  double y_m;
  double yaw_deg;  // direction of the jib
  double mast_height_m;
  double jib_length_m;
};
// Both stand north and east of the spawns (spawns lie within x -2..58, y -13..25; the gantry crane
// south of them; every spawn is 20 m or more from the structures). Crane B's jib passes 4.5 m
// beyond crane A's jib tip in plan, 20 m higher.
constexpr TowerCraneLayout kCraneA{20.0, 50.0, 0.0, 60.0, 45.0};
constexpr TowerCraneLayout kCraneB{95.0, 25.0, 135.0, 80.0, 50.0};

// Tower crane parts in the crane frame (origin at the mast foot, x along the jib, z up).
constexpr double kMastFoot_m = 0.3;  // chords start inside the foundation
Vec3 FoundationSize() { return {5.0, 5.0, 1.2}; }
constexpr double kSlewingSide_m = 3.0;   // the slewing unit is a box on the mast top
constexpr double kSlewingBelowTop_m = 0.3;
constexpr double kSlewingHeight_m = 2.6;
constexpr double kJibRoot_m = 0.5;              // jib and counter-jib chords start this far from the axis
constexpr double kJibBottomAboveTop_m = 0.5;    // jib bottom chord axes above the mast top
constexpr double kCounterJibLength_m = 15.0;
constexpr double kHeadBase_m = 2.0;  // tower head: a tapered square post above the slewing unit
constexpr double kHeadHeight_m = 7.0;
constexpr double kHeadTopScale = 0.25;
constexpr double kHeadEmbed_m = 0.4;  // into the slewing unit, below the jib's top chords
constexpr double kTieSection_m = 0.12;     // pendant ties from the head to the jibs
constexpr double kTieEmbed_m = 0.3;        // into the head's top
constexpr double kTieJibFraction = 2.0 / 3.0;  // where along the jib the ties hold it
constexpr double kTieEndInset_m = 1.0;         // counter-jib ties end this far from its end
constexpr double kCabLength_m = 2.2;           // along the jib
constexpr double kCabWidth_m = 2.0;
constexpr double kCabHeight_m = 2.2;
constexpr double kCabEmbed_m = 0.2;  // into the slewing unit's side
// The cab hangs on the slewing unit's +y side beside the jib root (the jib spans |y| < 0.9 m).
constexpr double kCabCentreX_m = 1.0;
constexpr double kCabCentreAboveTop_m = 0.9;
constexpr double kCounterweightLength_m = 2.4;
constexpr double kCounterweightWidth_m = 2.4;
constexpr double kCounterweightHeight_m = 3.0;
constexpr double kCounterweightInset_m = 0.3;  // from the counter-jib end
constexpr double kCounterweightAboveChord_m = 0.2;  // its top above the bottom chord axes

// The gantry crane: girder along x over two leg frames standing on rails along y.
constexpr double kGantryX_m = 45.0;
constexpr double kGantryY_m = -40.0;
constexpr double kGantrySpan_m = 50.0;  // between the leg frames
Vec3 SillSize() { return {1.4, 18.0, 1.0}; }
constexpr double kLegSection_m = 1.2;
constexpr double kLegFootY_m = 7.0;  // leg feet and heads from the frame centre, along y
constexpr double kLegHeadY_m = 2.0;
constexpr double kLegFootZ_m = 0.8;  // inside the sill
constexpr double kLegHeadZ_m = 20.5;  // inside the portal beam
Vec3 PortalBeamSize() { return {2.0, 6.0, 1.5}; }
Vec3 GirderSize() { return {56.0, 2.4, 3.0}; }
constexpr double kGirderBottom_m = 21.0;  // the portal beams reach 0.25 m into it
Vec3 TrolleySize() { return {4.0, 3.2, 1.6}; }
constexpr double kTrolleyOffsetX_m = -7.0;  // from the girder centre
constexpr double kTrolleyEmbed_m = 0.2;

constexpr double kMastBoxSegment_m = 20.0;
constexpr double kBoxMargin_m = 1.0;
// Spacing of the interest-point grid: lattice faces narrower than one step carry a single line of
// points, so the count follows member length; ~5,000 points.
constexpr double kDefaultPointSpacing_m = 1.5;

// Appends the lattice from `start` (centre of its first section) along the unit vector `along`.
void AddLattice(std::vector<Part>& parts, const Vec3& start, const Vec3& along, const Vec3& across, double length_m,
                const LatticeSection& section) {
  const Vec3 up = along.cross(across);
  const auto corner = [&](double sa, double su) {
    return Vec3(start + 0.5 * sa * section.width_m * across + 0.5 * su * section.depth_m * up);
  };
  for (const auto& [sa, su] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    const Vec3 c = corner(sa, su);
    parts.push_back({Frustum::Beam(c, c + length_m * along, section.chord_m, section.chord_m, across)});
  }
  // Each side face: its two chords and its outward normal.
  struct SideFace {
    Vec3 a, b, normal;
  };
  const SideFace faces[] = {{corner(1, -1), corner(1, 1), across},
                            {corner(-1, -1), corner(-1, 1), -across},
                            {corner(-1, 1), corner(1, 1), up},
                            {corner(-1, -1), corner(1, -1), -up}};
  const int panels = std::max(1, static_cast<int>(std::lround(length_m / section.panel_m)));
  const double panel = length_m / static_cast<double>(panels);
  for (const auto& face : faces) {
    for (int j = 0; j < panels; ++j) {
      const Vec3 from = face.a + static_cast<double>(j) * panel * along;
      const Vec3 to = face.b + static_cast<double>(j + 1) * panel * along;
      parts.push_back({Frustum::Beam(from, to, section.brace_m, section.brace_m, face.normal)});
    }
  }
}

// Parts [first, end) of `parts`.
std::span<const Part> PartsFrom(const std::vector<Part>& parts, std::size_t first) {
  return std::span(parts).subspan(first);
}

// A tower crane's frame: origin at the mast foot, x along the jib, z up.
struct CraneFrame {
  Vec3 origin;
  Mat3 R;
  [[nodiscard]] Vec3 At(double x, double y, double z) const { return origin + R * Vec3(x, y, z); }
  // The corners of a box whose axes are R, in this frame.
  [[nodiscard]] std::pair<Vec3, Vec3> Extent(const OrientedBox& box) const {
    const Vec3 centre = R.transpose() * (box.center_m - origin);
    return {centre - 0.5 * box.size_m, centre + 0.5 * box.size_m};
  }
  // The box with corners lo and hi in this frame.
  [[nodiscard]] OrientedBox Box(const Vec3& lo, const Vec3& hi) const {
    OrientedBox box;
    box.R_world_box = R;
    box.center_m = At(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.5 * (lo.z() + hi.z()));
    box.size_m = hi - lo;
    return box;
  }
};

double HeadBottom(double mast_top_m) {
  return mast_top_m - kSlewingBelowTop_m + kSlewingHeight_m - kHeadEmbed_m;
}

// Foundation (not inspected), mast, slewing unit, cab and tower head, with the mast boxes: 20 m
// segments around the mast, the top one also holding the slewing unit, cab and head.
void AddMastAndTop(const CraneFrame& frame, double top, std::vector<Part>& parts, std::vector<OrientedBox>& boxes) {
  const Vec3 x_axis = frame.R.col(0);
  parts.push_back({Frustum::Cuboid(frame.At(0, 0, 0.5 * FoundationSize().z()), FoundationSize(), frame.R), false});
  const std::size_t mast_first = parts.size();
  AddLattice(parts, frame.At(0, 0, kMastFoot_m), Vec3::UnitZ(), x_axis, top - kMastFoot_m, kMastSection);
  const auto [mast_lo, mast_hi] = frame.Extent(EnclosingBox(PartsFrom(parts, mast_first), frame.R, kBoxMargin_m));

  const std::size_t top_first = parts.size();
  const double slewing_bottom = top - kSlewingBelowTop_m;
  parts.push_back({Frustum::Cuboid(frame.At(0, 0, slewing_bottom + 0.5 * kSlewingHeight_m),
                                   Vec3(kSlewingSide_m, kSlewingSide_m, kSlewingHeight_m), frame.R)});
  parts.push_back({Frustum::Cuboid(frame.At(kCabCentreX_m, 0.5 * (kSlewingSide_m + kCabWidth_m) - kCabEmbed_m,
                                            top + kCabCentreAboveTop_m),
                                   Vec3(kCabLength_m, kCabWidth_m, kCabHeight_m), frame.R)});
  parts.push_back({Frustum(RegularPolygon(frame.At(0, 0, HeadBottom(top)), Vec3::UnitZ(), x_axis,
                                          kHeadBase_m * std::numbers::sqrt2 / 2.0, 4),
                           Vec3(0, 0, kHeadHeight_m), kHeadTopScale)});
  const auto [top_lo, top_hi] = frame.Extent(EnclosingBox(PartsFrom(parts, top_first), frame.R, kBoxMargin_m));

  const int segments = static_cast<int>(std::lround(top / kMastBoxSegment_m));
  for (int k = 0; k < segments; ++k) {
    const bool last = k == segments - 1;
    Vec3 lo = last ? mast_lo.cwiseMin(top_lo) : mast_lo;
    Vec3 hi = last ? mast_hi.cwiseMax(top_hi) : mast_hi;
    lo.z() = static_cast<double>(k) * kMastBoxSegment_m;
    if (!last) hi.z() = lo.z() + kMastBoxSegment_m;
    boxes.push_back(frame.Box(lo, hi));
  }
}

// Jib along +x and counter-jib along -x with the counterweight under its end, each with its box, and
// the pendant ties from the head to their top chords.
void AddJibs(const CraneFrame& frame, const TowerCraneLayout& layout, std::vector<Part>& parts,
             std::vector<OrientedBox>& boxes) {
  const Vec3 x_axis = frame.R.col(0);
  const Vec3 y_axis = frame.R.col(1);
  const double top = layout.mast_height_m;
  // Ties run from inside the head's top. Their sections are set up by the vertical: ties sharing
  // the head end and lying in one plane would otherwise have coinciding faces.
  const Vec3 tie_start = frame.At(0, 0, HeadBottom(top) + kHeadHeight_m - kTieEmbed_m);
  const auto add_tie = [&](const Vec3& chord_point) {
    parts.push_back({Frustum::Beam(tie_start, chord_point, kTieSection_m, kTieSection_m, Vec3::UnitZ())});
  };

  const double jib_centre_z = top + kJibBottomAboveTop_m + 0.5 * kJibSection.depth_m;
  const std::size_t jib_first = parts.size();
  AddLattice(parts, frame.At(kJibRoot_m, 0, jib_centre_z), x_axis, y_axis, layout.jib_length_m, kJibSection);
  boxes.push_back(EnclosingBox(PartsFrom(parts, jib_first), frame.R, kBoxMargin_m));
  const double jib_top_z = jib_centre_z + 0.5 * kJibSection.depth_m;
  const double tie_x = kJibRoot_m + kTieJibFraction * layout.jib_length_m;
  for (double side : {-1.0, 1.0}) add_tie(frame.At(tie_x, side * 0.5 * kJibSection.width_m, jib_top_z));

  const double counter_centre_z = top + kJibBottomAboveTop_m + 0.5 * kCounterJibSection.depth_m;
  const std::size_t counter_first = parts.size();
  AddLattice(parts, frame.At(-kJibRoot_m, 0, counter_centre_z), -x_axis, -y_axis, kCounterJibLength_m,
             kCounterJibSection);
  const double counter_end = kJibRoot_m + kCounterJibLength_m;
  const double weight_top = top + kJibBottomAboveTop_m + kCounterweightAboveChord_m;
  parts.push_back({Frustum::Cuboid(frame.At(-(counter_end - kCounterweightInset_m - 0.5 * kCounterweightLength_m), 0,
                                            weight_top - 0.5 * kCounterweightHeight_m),
                                   Vec3(kCounterweightLength_m, kCounterweightWidth_m, kCounterweightHeight_m),
                                   frame.R)});
  boxes.push_back(EnclosingBox(PartsFrom(parts, counter_first), frame.R, kBoxMargin_m));
  const double counter_top_z = counter_centre_z + 0.5 * kCounterJibSection.depth_m;
  for (double side : {-1.0, 1.0}) {
    add_tie(frame.At(-(counter_end - kTieEndInset_m), side * 0.5 * kCounterJibSection.width_m, counter_top_z));
  }
}

void AddTowerCrane(const TowerCraneLayout& layout, std::vector<Part>& parts, std::vector<OrientedBox>& boxes) {
  const CraneFrame frame{Vec3(layout.x_m, layout.y_m, 0.0), RotationZ(DegToRad(layout.yaw_deg))};
  AddMastAndTop(frame, layout.mast_height_m, parts, boxes);
  AddJibs(frame, layout, parts, boxes);
}

void AddGantryCrane(std::vector<Part>& parts, std::vector<OrientedBox>& boxes) {
  const Vec3 centre(kGantryX_m, kGantryY_m, 0.0);
  for (double side : {-1.0, 1.0}) {
    const Vec3 frame = centre + Vec3(0.5 * side * kGantrySpan_m, 0.0, 0.0);
    const std::size_t first = parts.size();
    parts.push_back({Frustum::Cuboid(frame + Vec3(0, 0, 0.5 * SillSize().z()), SillSize())});
    for (double leg : {-1.0, 1.0}) {
      parts.push_back({Frustum::Beam(frame + Vec3(0, leg * kLegFootY_m, kLegFootZ_m),
                                     frame + Vec3(0, leg * kLegHeadY_m, kLegHeadZ_m), kLegSection_m, kLegSection_m,
                                     Vec3::UnitX())});
    }
    parts.push_back({Frustum::Cuboid(frame + Vec3(0, 0, kLegHeadZ_m), PortalBeamSize())});
    boxes.push_back(EnclosingBox(PartsFrom(parts, first), Mat3::Identity(), kBoxMargin_m));
  }
  const Vec3 girder_centre = centre + Vec3(0, 0, kGirderBottom_m + 0.5 * GirderSize().z());
  parts.push_back({Frustum::Cuboid(girder_centre, GirderSize())});
  const double girder_top = kGirderBottom_m + GirderSize().z();
  parts.push_back({Frustum::Cuboid(centre + Vec3(kTrolleyOffsetX_m, 0, girder_top - kTrolleyEmbed_m +
                                                                          0.5 * TrolleySize().z()),
                                   TrolleySize())});
  // The girder and trolley in two boxes, split at the girder centre.
  const OrientedBox whole = EnclosingBox(PartsFrom(parts, parts.size() - 2), Mat3::Identity(), kBoxMargin_m);
  for (double side : {-1.0, 1.0}) {
    OrientedBox half = whole;
    half.size_m.x() = 0.5 * whole.size_m.x();
    half.center_m.x() = kGantryX_m + 0.5 * side * half.size_m.x();
    boxes.push_back(half);
  }
}

}  // namespace

ScenarioSpec MakeCranesScenario(double point_spacing_m) {
  ScenarioSpec spec = BuiltinSpec("cranes", 180.0, 1.5);
  std::vector<Part> parts;
  std::vector<OrientedBox> boxes;
  AddTowerCrane(kCraneA, parts, boxes);
  AddTowerCrane(kCraneB, parts, boxes);
  AddGantryCrane(parts, boxes);

  Structure structure =
      AssembleStructure(parts, boxes, point_spacing_m > 0.0 ? point_spacing_m : kDefaultPointSpacing_m);
  spec.mesh = std::move(structure.mesh);
  spec.interest_points = std::move(structure.interest_points);
  spec.boxes = std::move(boxes);

  // The crane spawn layout (docs/caric-rules.md §13).
  spec.gcs_position_m = GroundStation(-2.0, 8.0);
  spec.vehicles = {GroundSpawn("jurong", Role::kExplorer, 0.0, 8.0),
                   GroundSpawn("raffles", Role::kExplorer, 31.0, 0.0),
                   GroundSpawn("sentosa", Role::kPhotographer, 58.0, -13.0),
                   GroundSpawn("changi", Role::kPhotographer, 4.0, 8.0),
                   GroundSpawn("nanyang", Role::kPhotographer, -2.0, 25.0)};
  return spec;
}

}  // namespace si::builtin
