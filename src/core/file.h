#pragma once
// Whole-file reads and atomic writes (temporary name, then rename), with errors naming the path.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"

namespace si {

// Reads a regular file; at most `max_bytes` (a guard against reading something that is not a data file).
Expected<std::string> ReadFile(const std::filesystem::path& path, std::size_t max_bytes = std::size_t{1} << 32);

// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so that a reader
// never sees a half-written file.
Status WriteFileAtomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace si
