#include "world/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>

#include "core/file.h"
#include "core/parse.h"

namespace si {
namespace {

constexpr std::size_t kStlHeaderBytes = 80;
constexpr std::size_t kStlPreambleBytes = kStlHeaderBytes + 4;
constexpr std::size_t kStlTriangleBytes = 50;
// Mesh files beyond this are refused before reading: far larger than any inspection scene.
constexpr std::size_t kMaxMeshFileBytes = std::size_t{2} << 30;

float ReadFloat(const char* p) {
  float value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

std::uint32_t ReadU32(const char* p) {
  std::uint32_t value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

bool StartsWithSolid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return bytes.substr(i, 5) == "solid" &&
         (i + 5 == bytes.size() || std::isspace(static_cast<unsigned char>(bytes[i + 5])));
}

TriangleMesh ParseBinaryStl(std::string_view bytes, const std::string& source) {
  const std::uint32_t count = ReadU32(bytes.data() + kStlHeaderBytes);
  const std::size_t expected = kStlPreambleBytes + std::size_t{count} * kStlTriangleBytes;
  if (expected != bytes.size()) {
    throw InputError(source + ": binary STL header says " + std::to_string(count) + " triangles, which needs " +
                     std::to_string(expected) + " bytes, but the file has " + std::to_string(bytes.size()) +
                     (expected > bytes.size() ? " (truncated)" : " (extra bytes after the last triangle)"));
  }
  TriangleMesh mesh;
  mesh.vertices_m.reserve(std::size_t{count} * 3);
  mesh.triangles.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t offset = kStlPreambleBytes + std::size_t{t} * kStlTriangleBytes;
    const char* record = bytes.data() + offset + 12;  // skip the stored normal: recomputed from vertices
    const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
    for (int corner = 0; corner < 3; ++corner) {
      const char* p = record + corner * 12;
      const Vec3f v(ReadFloat(p), ReadFloat(p + 4), ReadFloat(p + 8));
      if (!v.allFinite()) {
        throw InputError(source + ": byte offset " +
                         std::to_string(offset + 12 + static_cast<std::size_t>(corner) * 12) + ": triangle " +
                         std::to_string(t) + " has a non-finite vertex coordinate");
      }
      mesh.vertices_m.push_back(v);
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
  }
  return mesh;
}

// Whitespace tokenizer that knows the line of each token, for ASCII formats.
class Tokenizer {
 public:
  explicit Tokenizer(std::string_view text) : text_(text) {}

  // The next token, or an empty view at the end of the text.
  std::string_view Next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  // Skips the rest of the current line (e.g. a solid's name).
  void SkipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  [[nodiscard]] int line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

TriangleMesh ParseAsciiStl(std::string_view text, const std::string& source) {
  Tokenizer tokens(text);
  auto fail = [&](const std::string& what) -> InputError {
    return InputError(source + ": line " + std::to_string(tokens.line()) + ": " + what);
  };
  auto expect = [&](std::string_view keyword) {
    const auto token = tokens.Next();
    if (token != keyword) {
      throw fail("expected '" + std::string(keyword) + "', found " +
                 (token.empty() ? std::string("the end of the file") : "'" + std::string(token) + "'"));
    }
  };
  auto number = [&](const char* what) {
    const auto token = tokens.Next();
    const auto value = ParseFiniteDouble(token);
    if (!value)
      throw fail(std::string("expected a finite number for the ") + what + ", found '" + std::string(token) + "'");
    return *value;
  };

  TriangleMesh mesh;
  int solids = 0;
  for (auto token = tokens.Next(); !token.empty(); token = tokens.Next()) {
    if (token != "solid") throw fail("expected 'solid', found '" + std::string(token) + "'");
    ++solids;
    tokens.SkipLine();
    for (;;) {
      token = tokens.Next();
      if (token == "endsolid") {
        tokens.SkipLine();
        break;
      }
      if (token != "facet") {
        throw fail("expected 'facet' or 'endsolid', found " +
                   (token.empty() ? std::string("the end of the file") : "'" + std::string(token) + "'"));
      }
      expect("normal");
      for (int i = 0; i < 3; ++i) number("facet normal");
      expect("outer");
      expect("loop");
      const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
      for (int corner = 0; corner < 3; ++corner) {
        expect("vertex");
        const double x = number("vertex x");
        const double y = number("vertex y");
        const double z = number("vertex z");
        mesh.vertices_m.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
        if (!mesh.vertices_m.back().allFinite()) throw fail("vertex coordinate out of single-precision range");
      }
      expect("endloop");
      expect("endfacet");
      mesh.triangles.push_back({first, first + 1, first + 2});
    }
  }
  if (solids == 0) throw InputError(source + ": ASCII STL without any 'solid'");
  return mesh;
}

// One OBJ face corner "i", "i/t", "i//n" or "i/t/n": the vertex index, resolved (negative = relative).
std::uint32_t ParseObjCorner(std::string_view corner, std::size_t vertex_count, const std::string& where) {
  const auto slash = corner.find('/');
  const auto index = ParseInteger(corner.substr(0, slash));
  if (!index || *index == 0) {
    throw InputError(where + ": face corner '" + std::string(corner) + "' is not a vertex index (1-based or negative)");
  }
  const long long count = static_cast<long long>(vertex_count);
  const long long resolved = *index > 0 ? *index - 1 : count + *index;
  if (resolved < 0 || resolved >= count) {
    throw InputError(where + ": face refers to vertex " + std::to_string(*index) + " but only " +
                     std::to_string(vertex_count) + " vertices are defined so far");
  }
  return static_cast<std::uint32_t>(resolved);
}

TriangleMesh ParseObjText(std::string_view text, const std::string& source) {
  TriangleMesh mesh;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = Trim(line);
    if (line.empty()) {
      if (end == text.size()) break;
      continue;
    }
    const std::string where = source + ": line " + std::to_string(line_number);
    Tokenizer tokens(line);
    const auto keyword = tokens.Next();
    if (keyword == "v") {
      double xyz[3];
      for (double& c : xyz) {
        const auto token = tokens.Next();
        const auto value = ParseFiniteDouble(token);
        if (!value)
          throw InputError(where + ": expected three finite vertex coordinates, found '" + std::string(token) + "'");
        c = *value;
      }
      mesh.vertices_m.emplace_back(static_cast<float>(xyz[0]), static_cast<float>(xyz[1]), static_cast<float>(xyz[2]));
      if (!mesh.vertices_m.back().allFinite())
        throw InputError(where + ": vertex coordinate out of single-precision range");
    } else if (keyword == "f") {
      std::vector<std::uint32_t> corners;
      for (auto token = tokens.Next(); !token.empty(); token = tokens.Next()) {
        corners.push_back(ParseObjCorner(token, mesh.vertices_m.size(), where));
      }
      if (corners.size() < 3)
        throw InputError(where + ": a face needs at least 3 vertices, found " + std::to_string(corners.size()));
      for (std::size_t i = 1; i + 1 < corners.size(); ++i)
        mesh.triangles.push_back({corners[0], corners[i], corners[i + 1]});
    } else if (keyword == "vt" || keyword == "vn" || keyword == "vp" || keyword == "g" || keyword == "o" ||
               keyword == "s" || keyword == "usemtl" || keyword == "mtllib" || keyword == "l" || keyword == "p") {
      // Texture, normal and grouping statements carry nothing the structure needs.
    } else {
      throw InputError(where + ": unknown OBJ statement '" + std::string(keyword) + "'");
    }
    if (end == text.size()) break;
  }
  return mesh;
}

std::string LowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

Expected<TriangleMesh> ParseStl(std::string_view bytes, const std::string& source) {
  return Capture([&] {
    if (bytes.size() >= kStlPreambleBytes &&
        kStlPreambleBytes + std::size_t{ReadU32(bytes.data() + kStlHeaderBytes)} * kStlTriangleBytes == bytes.size()) {
      return ParseBinaryStl(bytes, source);  // binary files may also start with "solid"
    }
    if (StartsWithSolid(bytes)) return ParseAsciiStl(bytes, source);
    if (bytes.size() < kStlPreambleBytes) {
      throw InputError(source + ": " + std::to_string(bytes.size()) +
                       " bytes is too short for a binary STL (84-byte header) and it is not ASCII STL");
    }
    return ParseBinaryStl(bytes, source);  // reports the count / size mismatch
  });
}

Expected<TriangleMesh> ParseObj(std::string_view text, const std::string& source) {
  return Capture([&] { return ParseObjText(text, source); });
}

Expected<TriangleMesh> LoadStl(const std::filesystem::path& path) {
  auto bytes = ReadFile(path, kMaxMeshFileBytes);
  if (!bytes) return bytes.error();
  return ParseStl(*bytes, path.string());
}

Expected<TriangleMesh> LoadObj(const std::filesystem::path& path) {
  auto bytes = ReadFile(path, kMaxMeshFileBytes);
  if (!bytes) return bytes.error();
  return ParseObj(*bytes, path.string());
}

Expected<TriangleMesh> LoadMesh(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".stl") return LoadStl(path);
  if (ext == ".obj") return LoadObj(path);
  return Error{path.string() + ": unknown mesh format '" + ext + "' (expected .stl or .obj)"};
}

std::string EncodeBinaryStl(const TriangleMesh& mesh) {
  std::string bytes(kStlPreambleBytes + mesh.triangles.size() * kStlTriangleBytes, '\0');
  const char header[] = "binary STL written by swarm-inspect";
  std::memcpy(bytes.data(), header, sizeof header - 1);
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  std::memcpy(bytes.data() + kStlHeaderBytes, &count, sizeof count);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    char* record = bytes.data() + kStlPreambleBytes + t * kStlTriangleBytes;
    const Vec3f& a = mesh.vertices_m[mesh.triangles[t][0]];
    const Vec3f& b = mesh.vertices_m[mesh.triangles[t][1]];
    const Vec3f& c = mesh.vertices_m[mesh.triangles[t][2]];
    Vec3f n = (b - a).cross(c - a);
    if (n.norm() > 0.0f) n.normalize();
    const Vec3f values[4] = {n, a, b, c};
    for (int i = 0; i < 4; ++i) std::memcpy(record + i * 12, values[i].data(), 12);
  }
  return bytes;
}

Status SaveBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& path) {
  return WriteFileAtomic(path, EncodeBinaryStl(mesh));
}

}  // namespace si
