#include "scenario/builtin/sky_deck.h"

#include <array>

#include "scenario/builtin/towers_layout.h"

namespace si::builtin {
namespace {

// Deck frame: origin at the deck's centre at ground level, axes the world's. The deck spans
// |x| <= 57.5, |y| <= 12.5, z 55..60. Every detail's faces keep off the others' planes (spans below
// differ by 5 cm or more where they could meet), so that no two faces coincide.
constexpr double kDeckHalfLength_m = 0.5 * mbs::kDeckLength_m;
constexpr double kDeckHalfWidth_m = 0.5 * mbs::kDeckWidth_m;
constexpr double kModule_m = 2.5;  // rib, fin and strip pitch

// Underside: ribs across the deck every module, their ends in the edge beams; a spine along the middle.
constexpr int kRibs = 46;  // 115 m / 2.5 m
constexpr double kRibWidth_m = 0.4;
constexpr Span kRibY{-11.9, 11.9};
constexpr Span kRibZ{54.2, 55.3};
constexpr Span kSpineX{-57.0, 57.0};
constexpr Span kSpineY{-0.3, 0.3};
constexpr Span kSpineZ{54.1, 55.35};
constexpr Span kEdgeBeamX{-57.1, 57.1};
constexpr Span kEdgeBeamY{11.5, 12.2};  // and mirrored
constexpr Span kEdgeBeamZ{54.0, 55.4};

// Fascia fins on the sides, hanging below the deck and rising above its top.
constexpr double kFinWidth_m = 0.2;
constexpr Span kFinDepth{-0.2, 0.3};  // outward from the deck's side
constexpr Span kFinZ{54.6, 60.2};
constexpr int kEndFins = 10;  // 25 m / 2.5 m

// Top: raised strips across the deck every module and four along it make the panels.
constexpr int kStrips = 45;  // at x = k * 2.5 m, |k| <= 22
constexpr double kStripWidth_m = 0.3;
constexpr Span kStripY{-11.6, 11.6};
constexpr Span kStripZ{59.9, 60.12};
constexpr std::array<double, 4> kLongStripY = {-7.5, -4.0, 4.0, 7.5};
constexpr Span kLongStripX{-56.5, 56.5};
constexpr Span kLongStripZ{59.92, 60.1};
// Parapets round the top: the side ones between the end ones.
constexpr Span kSideParapetX{-57.2, 57.2};
constexpr Span kSideParapetY{11.95, 12.35};  // and mirrored
constexpr Span kSideParapetZ{59.8, 61.0};
constexpr Span kEndParapetX{56.95, 57.35};  // and mirrored
constexpr Span kEndParapetY{-12.4, 12.4};
constexpr Span kEndParapetZ{59.75, 60.95};

// Equipment stands in the deck (from z = 59.85) between the strips along it.
constexpr double kEquipmentBase_m = 59.85;
constexpr std::array<double, 3> kUnitX = {-28.0, 0.0, 28.0};  // air-handling units over the towers
constexpr Span kUnitY{4.75, 6.75};                            // and mirrored
constexpr double kUnitHalfLength_m = 1.5;
constexpr double kUnitTop_m = 61.25;
constexpr std::array<double, 4> kTankX = {-42.0, -14.0, 14.0, 42.0};  // water tanks on the axis
constexpr double kTankRadius_m = 1.0;
constexpr double kTankTop_m = 61.45;
constexpr int kTankSides = 12;
// Planters in two rows near the sides, each between two strips across, a tree on each.
constexpr int kPlantersPerHalfRow = 11;  // at x = ±(1.25 + 5 j)
constexpr double kPlanterRowY_m = 9.5;
constexpr double kPlanterHalfSide_m = 0.8;
constexpr double kPlanterTop_m = 60.6;
constexpr double kTreeBase_m = 60.5;
constexpr double kTreeTop_m = 61.8;
constexpr double kTreeRadius_m = 0.6;
constexpr double kTreeTopScale = 0.15;
constexpr int kTreeSides = 10;
constexpr std::array<double, 2> kMastX = {-35.0, 35.0};
constexpr double kMastRadius_m = 0.12;
constexpr double kMastTop_m = 61.9;

Span Around(double centre_m, double half_m) { return {centre_m - half_m, centre_m + half_m}; }
Span Mirrored(Span s) { return {-s.hi_m, -s.lo_m}; }

class DeckBuilder {
 public:
  explicit DeckBuilder(std::vector<Part>& parts) : parts_(parts) {}

  void Box(Span x, Span y, Span z, bool inspectable) {
    parts_.push_back({CuboidIn(origin_, Mat3::Identity(), x, y, z), inspectable});
  }
  // A vertical prism (top_scale 1) or cone on a regular polygon, a flat side facing +x.
  void Upright(double x, double y, double radius_m, int sides, Span z, double top_scale, bool inspectable) {
    const Vec3 centre = origin_ + Vec3(x, y, z.lo_m);
    parts_.push_back({Frustum(RegularPolygon(centre, Vec3::UnitZ(), Vec3::UnitX(), radius_m, sides),
                              Vec3(0, 0, z.hi_m - z.lo_m), top_scale),
                      inspectable});
  }

 private:
  std::vector<Part>& parts_;
  Vec3 origin_{mbs::kCentreX_m, mbs::kCentreY_m, 0.0};
};

double ModuleCentre(int k, int count) { return (static_cast<double>(k) - 0.5 * (count - 1)) * kModule_m; }

void AddUnderside(DeckBuilder& deck) {
  for (int k = 0; k < kRibs; ++k) deck.Box(Around(ModuleCentre(k, kRibs), 0.5 * kRibWidth_m), kRibY, kRibZ, false);
  deck.Box(kSpineX, kSpineY, kSpineZ, false);
  deck.Box(kEdgeBeamX, kEdgeBeamY, kEdgeBeamZ, false);
  deck.Box(kEdgeBeamX, Mirrored(kEdgeBeamY), kEdgeBeamZ, false);
}

void AddFascia(DeckBuilder& deck) {
  const Span side{kDeckHalfWidth_m + kFinDepth.lo_m, kDeckHalfWidth_m + kFinDepth.hi_m};
  for (int k = 0; k < kRibs; ++k) {
    const Span x = Around(ModuleCentre(k, kRibs), 0.5 * kFinWidth_m);
    deck.Box(x, side, kFinZ, false);
    deck.Box(x, Mirrored(side), kFinZ, false);
  }
  const Span end{kDeckHalfLength_m + kFinDepth.lo_m, kDeckHalfLength_m + kFinDepth.hi_m};
  for (int k = 0; k < kEndFins; ++k) {
    const Span y = Around(ModuleCentre(k, kEndFins), 0.5 * kFinWidth_m);
    deck.Box(end, y, kFinZ, false);
    deck.Box(Mirrored(end), y, kFinZ, false);
  }
}

void AddTopSurface(DeckBuilder& deck) {
  for (int k = 0; k < kStrips; ++k) {
    deck.Box(Around(ModuleCentre(k, kStrips), 0.5 * kStripWidth_m), kStripY, kStripZ, false);
  }
  for (double y : kLongStripY) deck.Box(kLongStripX, Around(y, 0.5 * kStripWidth_m), kLongStripZ, false);
  deck.Box(kSideParapetX, kSideParapetY, kSideParapetZ, false);
  deck.Box(kSideParapetX, Mirrored(kSideParapetY), kSideParapetZ, false);
  deck.Box(kEndParapetX, kEndParapetY, kEndParapetZ, false);
  deck.Box(Mirrored(kEndParapetX), kEndParapetY, kEndParapetZ, false);
}

void AddEquipment(DeckBuilder& deck) {
  for (double x : kUnitX) {
    for (Span y : {kUnitY, Mirrored(kUnitY)}) {
      deck.Box(Around(x, kUnitHalfLength_m), y, {kEquipmentBase_m, kUnitTop_m}, true);
    }
  }
  for (double x : kTankX) deck.Upright(x, 0.0, kTankRadius_m, kTankSides, {kEquipmentBase_m, kTankTop_m}, 1.0, true);
  for (int j = 0; j < kPlantersPerHalfRow; ++j) {
    const double offset = 0.5 * kModule_m + 2.0 * kModule_m * static_cast<double>(j);
    for (double x : {-offset, offset}) {
      for (double y : {-kPlanterRowY_m, kPlanterRowY_m}) {
        deck.Box(Around(x, kPlanterHalfSide_m), Around(y, kPlanterHalfSide_m), {kEquipmentBase_m, kPlanterTop_m}, true);
        deck.Upright(x, y, kTreeRadius_m, kTreeSides, {kTreeBase_m, kTreeTop_m}, kTreeTopScale, false);
      }
    }
  }
  for (double x : kMastX) deck.Upright(x, 0.0, kMastRadius_m, 6, {kEquipmentBase_m, kMastTop_m}, 1.0, false);
}

}  // namespace

void AddSkyDeck(std::vector<Part>& parts) {
  parts.push_back(mbs::PlainDeck());
  DeckBuilder deck(parts);
  AddUnderside(deck);
  AddFascia(deck);
  AddTopSurface(deck);
  AddEquipment(deck);
}

}  // namespace si::builtin
