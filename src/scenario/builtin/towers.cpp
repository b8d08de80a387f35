// `towers`, the default built-in scenario: a Marina Bay Sands-like building in the CARIC mbs layout,
// of plain solids (its interpretation is in towers_layout.h).

#include "scenario/builtin/solids.h"
#include "scenario/builtin/towers_layout.h"

namespace si::builtin {

ScenarioSpec MakeTowersScenario(double point_spacing_m) {
  ScenarioSpec spec = BuiltinSpec("towers", mbs::kTimeLimit_s, mbs::kRDes_mm_per_px);
  mbs::Layout layout = mbs::PlainLayout();
  Structure structure = AssembleStructure(layout.parts, layout.boxes,
                                          point_spacing_m > 0.0 ? point_spacing_m : mbs::kDefaultPointSpacing_m);
  spec.mesh = std::move(structure.mesh);
  spec.interest_points = std::move(structure.interest_points);
  spec.boxes = std::move(layout.boxes);
  mbs::PlaceOnSite(spec, spec.mesh.Bounds());
  return spec;
}

}  // namespace si::builtin
