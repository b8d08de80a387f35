#pragma once
// `run --single-box`: the paper's single-UAV experiment inspects one axis-aligned box around the whole
// building (130 x 70 x 60 m on mbs) instead of the scenario's boxes. We take the axis-aligned bounds of
// the scenario's boxes (every interest point lies inside them, so inside the new box too), grow them by
// `margin_m` horizontally and at the top, and keep the bottom. The result is checked like any scenario.

#include <memory>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si {

constexpr double kSingleBoxMargin_m = 5.0;

Expected<std::shared_ptr<const Scenario>> WithSingleBox(const Scenario& scenario, double margin_m = kSingleBoxMargin_m);

}  // namespace si
