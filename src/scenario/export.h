#pragma once
// Writes a scenario as files that load back identically: <name>.stl (binary STL), <name>_interest_points.pcd
// (CARIC layout) and <name>.yaml (this project's format, referring to the two).

#include <filesystem>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si {

struct ExportedFiles {
  std::filesystem::path yaml;
  std::filesystem::path mesh;
  std::filesystem::path interest_points;
};

// Creates `folder` if needed; each file is written atomically.
Expected<ExportedFiles> ExportScenario(const ScenarioSpec& spec, const std::filesystem::path& folder);

}  // namespace si
