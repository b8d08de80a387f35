#pragma once
// Curtain-wall detail on a slab's vertical facade (towers_dense.cpp): glass set back behind the
// slab's face, vertical mullion fins between window bays, a floor band at every storey, a crown band
// around the top and, per window, a sill and a sunshade blade. The parts are trim: in the mesh, hiding
// the glass behind them, but carrying no interest points. The glass itself is the slab's body, which
// the caller adds inset by kGlassRecess_m. Internal to src/scenario/builtin.
//
// Depths s are outward from the slab's face (s = 0), the glass at s = -kGlassRecess_m; trim reaches
// back into the body, so that it joins it. Along the facade, u runs from -length/2 to +length/2.

#include <vector>

#include "scenario/builtin/solids.h"

namespace si::builtin {

inline constexpr double kGlassRecess_m = 0.4;
// Floor bands and the crown reach back to s = -kBandBack_m.
inline constexpr double kBandBack_m = 0.9;

// A facade without detail: the vertical rectangle of a slab's face.
struct FacadePlane {
  Vec3 foot_m;      // centre of the bottom edge, at ground level
  Vec3 out;         // outward horizontal unit normal
  double length_m;  // along the facade
};

// The facade's axes as columns: along it (u), outward (s), up (z); a rotation.
Mat3 FacadeAxes(const FacadePlane& facade);

struct CurtainWall {
  int floors;                 // storeys of equal height between the ground and the slab's roof
  double roof_m;              // the slab's roof height
  double corner_m;            // window bays stop this far from each end of the facade (corner piers)
  double bay_m;               // nominal bay width; the bays divide the span between the corners evenly
  double band_half_height_m;  // of the floor bands
  double band_end_m;          // floor bands and crown run to u = ±band_end_m
  Span crown_z;               // the crown band around the top storey
  double mullion_top_m;
};

// Appends the wall's trim: mullions, then floor bands, the crown, then the sills and blades of each
// storey from the ground up, bays in u order. Facade sides that meet at a corner need different band
// heights, crowns and band ends: the caller keeps their faces from coinciding.
void AddCurtainWall(const FacadePlane& facade, const CurtainWall& wall, std::vector<Part>& parts);

}  // namespace si::builtin
