#pragma once
// Interest points in PCD v0.7, the layout CARIC ships (docs/caric-rules.md §12): DATA binary,
// fields `normal_x normal_y normal_z x y z _` (float32 each, `_` 4 padding bytes: 28 bytes a record),
// record count from POINTS/WIDTH, the file possibly zero-padded after the records. Point ids are the
// record indices.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "world/interest_point.h"

namespace si {

Expected<std::vector<InterestPoint>> ParseInterestPointsPcd(std::string_view bytes, const std::string& source);
Expected<std::vector<InterestPoint>> LoadInterestPointsPcd(const std::filesystem::path& path);

// Writes the CARIC layout (binary, 28-byte records) in the order given.
std::string EncodeInterestPointsPcd(const std::vector<InterestPoint>& points);

}  // namespace si
