#pragma once
// A whole CARIC scenario from a caric_mission checkout: mesh from worlds/<s>.world, interest points
// from models/<s>/<s>_interest_points.pcd, boxes from models/<s>/bounding_boxes/box_description.yaml,
// spawns and time limit from launch/run_<s>.launch, r_des from docs/caric-rules.md §13 (mbs 2.0,
// hangar 1.0, crane 1.5). The GCS spawn z is dropped to the mesh surface below it (or to 0 if
// nothing is below).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si {

// "mbs", "hangar", "crane".
const std::vector<std::string>& CaricScenarioNames();
// r_des of a CARIC scenario name, if it is one.
std::optional<double> CaricDesiredResolution(const std::string& name);

Expected<ScenarioSpec> LoadCaricScenario(const std::filesystem::path& caric_dir, const std::string& name);

}  // namespace si
