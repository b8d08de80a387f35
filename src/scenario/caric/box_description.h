#pragma once
// CARIC's models/<s>/bounding_boxes/box_description.yaml: entries
// `boxK: {center: [x,y,z], size: [sx,sy,sz], orientation: [16 numbers, 4x4 row-major]}`.
// Only the rotation part of the matrix is used; the centre comes from `center`. Boxes are returned in
// the order of K (box0, box1, ..., box10), not of the file.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "world/oriented_box.h"

namespace si {

Expected<std::vector<OrientedBox>> ParseCaricBoxes(std::string_view text, const std::string& source);
Expected<std::vector<OrientedBox>> LoadCaricBoxes(const std::filesystem::path& path);

}  // namespace si
