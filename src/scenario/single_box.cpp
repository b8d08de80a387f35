#include "scenario/single_box.h"

namespace si {

Expected<std::shared_ptr<const Scenario>> WithSingleBox(const Scenario& scenario, double margin_m) {
  if (scenario.boxes().empty()) return Error{"--single-box: scenario '" + scenario.name() + "' has no boxes"};
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  for (const auto& box : scenario.boxes()) {
    for (const auto& c : box.Corners()) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  }
  lo -= Vec3(margin_m, margin_m, 0.0);
  hi += Vec3::Constant(margin_m);
  ScenarioSpec spec = scenario.spec();
  OrientedBox box;
  box.center_m = (lo + hi) / 2;
  box.size_m = hi - lo;
  spec.boxes = {box};
  return Scenario::Build(std::move(spec));
}

}  // namespace si
