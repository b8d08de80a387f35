#include "scenario/builtin/facade.h"

#include <algorithm>
#include <cmath>

namespace si::builtin {
namespace {

constexpr double kMullionWidth_m = 0.12;
constexpr Span kMullionDepth{-0.8, 0.25};
constexpr Span kBandDepth{-kBandBack_m, 0.0};
// Sills stand a little proud of the glass; blades shade it, ending inside the mullions' depth.
constexpr Span kSillDepth{-0.5, -0.05};
constexpr Span kBladeDepth{-0.5, 0.2};
constexpr double kSillBelow_m = 0.05;  // below the window's bottom, inside the floor band
constexpr double kSillAbove_m = 0.08;
constexpr double kBladeBelowTop_m = 0.3;  // the blade's top below the window's top
constexpr double kBladeThickness_m = 0.06;
// Sills and blades end this far inside the mullions or corner piers beside them (less than half a
// mullion, so that the ends of neighbouring bays do not meet).
constexpr double kJambEmbed_m = 0.03;

}  // namespace

Mat3 FacadeAxes(const FacadePlane& facade) {
  Mat3 R;
  R.col(0) = facade.out.cross(Vec3::UnitZ());
  R.col(1) = facade.out;
  R.col(2) = Vec3::UnitZ();
  return R;
}

void AddCurtainWall(const FacadePlane& facade, const CurtainWall& wall, std::vector<Part>& parts) {
  const Mat3 R = FacadeAxes(facade);
  const auto trim = [&](Span u, Span s, Span z) { parts.push_back({CuboidIn(facade.foot_m, R, u, s, z), false}); };

  const double half_span = 0.5 * facade.length_m - wall.corner_m;
  const int bays = std::max(1, static_cast<int>(std::lround(2.0 * half_span / wall.bay_m)));
  const double bay = 2.0 * half_span / static_cast<double>(bays);
  const double half_mullion = 0.5 * kMullionWidth_m;
  for (int i = 1; i < bays; ++i) {
    const double u = -half_span + static_cast<double>(i) * bay;
    trim({u - half_mullion, u + half_mullion}, kMullionDepth, {0.0, wall.mullion_top_m});
  }

  const double storey = wall.roof_m / static_cast<double>(wall.floors);
  const double hb = wall.band_half_height_m;
  const Span band_u{-wall.band_end_m, wall.band_end_m};
  for (int k = 1; k < wall.floors; ++k) {
    const double level = static_cast<double>(k) * storey;
    trim(band_u, kBandDepth, {level - hb, level + hb});
  }
  trim(band_u, kBandDepth, wall.crown_z);

  for (int k = 0; k < wall.floors; ++k) {
    const double bottom = k == 0 ? 0.0 : static_cast<double>(k) * storey + hb;
    const double top = k + 1 == wall.floors ? wall.crown_z.lo_m : static_cast<double>(k + 1) * storey - hb;
    for (int b = 0; b < bays; ++b) {
      // The window between two mullions (or a mullion and a corner pier), the ends inside them.
      const double u0 = -half_span + static_cast<double>(b) * bay + (b == 0 ? 0.0 : half_mullion);
      const double u1 = -half_span + static_cast<double>(b + 1) * bay - (b + 1 == bays ? 0.0 : half_mullion);
      const Span u{u0 - kJambEmbed_m, u1 + kJambEmbed_m};
      if (k > 0) trim(u, kSillDepth, {bottom - kSillBelow_m, bottom + kSillAbove_m});  // none at the doors
      const double blade_top = top - kBladeBelowTop_m;
      trim(u, kBladeDepth, {blade_top - kBladeThickness_m, blade_top});
    }
  }
}

}  // namespace si::builtin
