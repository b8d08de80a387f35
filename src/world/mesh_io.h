#pragma once
// Mesh files: binary and ASCII STL, Wavefront OBJ. Loaders check what they read and return an Error
// naming the file, the byte offset or line, and what was expected.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"
#include "world/mesh.h"

namespace si {

// Parses STL bytes (binary or ASCII, detected from the content). `source` names the input in errors.
Expected<TriangleMesh> ParseStl(std::string_view bytes, const std::string& source);
Expected<TriangleMesh> ParseObj(std::string_view text, const std::string& source);

Expected<TriangleMesh> LoadStl(const std::filesystem::path& path);
Expected<TriangleMesh> LoadObj(const std::filesystem::path& path);
// Chooses the format by extension (.stl / .obj, any case).
Expected<TriangleMesh> LoadMesh(const std::filesystem::path& path);

std::string EncodeBinaryStl(const TriangleMesh& mesh);
Status SaveBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& path);

}  // namespace si
