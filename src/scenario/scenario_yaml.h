#pragma once
// swarm-inspect's own scenario file (YAML). Strict: an unknown key or a missing required key is an
// error naming the file, the line and the key. Paths inside it are relative to the YAML file.
//
//   format_version: 1
//   name: my-site
//   meshes:                       # merged into one structure
//     - file: site.stl            # .stl (binary/ASCII) or .obj
//       position_m: [0, 0, 0]     # optional placement: p -> R(rpy) * (scale .* p) + position
//       rpy_deg: [0, 0, 0]
//       scale: [1, 1, 1]
//   interest_points: site_interest_points.pcd   # CARIC PCD layout
//   boxes:
//     - {center_m: [x, y, z], size_m: [sx, sy, sz], yaw_deg: 30}   # or rotation: [9 numbers, row-major]
//   gcs_m: [x, y, z]
//   vehicles:
//     - {name: jurong, role: explorer, position_m: [0, 5, 0.1], yaw_deg: 0}
//   time_limit_s: 1800
//   r_des_mm_per_px: 2.0
//   camera: {hfov_deg: 80, ...}   # optional; also gimbal, explorer, photographer (vehicle models)
//
// Instead of meshes / interest_points / boxes, `generator: {name: towers, point_spacing_m: 1.7}` builds
// a built-in scenario; the other keys then override its values.

#include <filesystem>
#include <string>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si {

constexpr int kScenarioFormatVersion = 1;

Expected<ScenarioSpec> LoadScenarioYaml(const std::filesystem::path& path);
// The same for YAML text in memory: `path` names it in errors, and its folder is where the mesh and
// interest-point files are looked for.
Expected<ScenarioSpec> ParseScenarioYaml(const std::string& text, const std::filesystem::path& path);

// The YAML text for `spec`, referring to the given mesh and interest-point files (relative paths).
std::string EncodeScenarioYaml(const ScenarioSpec& spec, const std::string& mesh_file,
                               const std::string& interest_points_file);

}  // namespace si
