#include "scenario/caric/box_description.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "core/file.h"
#include "core/parse.h"

namespace si {
namespace {

// 1-based line of a node, for messages.
std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? std::string() : "line " + std::to_string(mark.line + 1) + ": ";
}

// K of "boxK" (K decimal digits), or nullopt if the key is not of that form.
std::optional<long long> BoxIndex(const std::string& key) {
  if (key.size() <= 3 || key.compare(0, 3, "box") != 0) return std::nullopt;
  const std::string digits = key.substr(3);
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    return std::nullopt;
  }
  return ParseInteger(digits);
}

class BoxParser {
 public:
  BoxParser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  std::vector<OrientedBox> Parse() const {
    try {
      return ParseRoot(YAML::Load(std::string(text_)));
    } catch (const YAML::Exception& e) {
      Fail((e.mark.is_null()
                ? std::string()
                : "line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) + ": ") +
           "malformed YAML: " + e.msg);
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const { throw InputError(source_ + ": " + what); }

  std::vector<OrientedBox> ParseRoot(const YAML::Node& root) const {
    if (!root.IsMap()) Fail(LineOf(root) + "expected a mapping of boxK entries (box0: {center, size, orientation})");
    std::map<long long, OrientedBox> boxes;  // sorted by K
    for (const auto& entry : root) {
      const YAML::Node& key_node = entry.first;
      if (!key_node.IsScalar()) Fail(LineOf(key_node) + "expected a key boxK (K a number)");
      const std::string key = key_node.Scalar();
      const auto index = BoxIndex(key);
      if (!index) Fail(LineOf(key_node) + "unknown top-level key '" + key + "', expected boxK (K a number)");
      if (boxes.contains(*index)) {
        Fail(LineOf(key_node) + "box '" + key + "': box index " + std::to_string(*index) + " appears twice");
      }
      boxes.emplace(*index, ParseBox(key, entry.second));
    }
    if (boxes.empty()) Fail("no boxK entries");
    std::vector<OrientedBox> out;
    out.reserve(boxes.size());
    for (auto& [index, box] : boxes) out.push_back(box);
    return out;
  }

  OrientedBox ParseBox(const std::string& name, const YAML::Node& node) const {
    const std::string where = "box '" + name + "'";
    if (!node.IsMap()) Fail(LineOf(node) + where + ": expected a mapping with center, size and orientation");
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("?");
      if (key != "center" && key != "size" && key != "orientation") {
        Fail(LineOf(entry.first) + where + ": unknown key '" + key + "', expected center, size and orientation");
      }
      if (!seen.insert(key).second) Fail(LineOf(entry.first) + where + ": key '" + key + "' appears twice");
    }
    OrientedBox box;
    const auto center = Numbers(node, "center", 3, where);
    const auto size = Numbers(node, "size", 3, where);
    const auto m = Numbers(node, "orientation", 16, where);
    box.center_m = Vec3(center[0], center[1], center[2]);
    box.size_m = Vec3(size[0], size[1], size[2]);
    if ((box.size_m.array() <= 0.0).any()) {
      std::ostringstream s;
      s << LineOf(node["size"]) << where << ": key 'size': every side must be > 0 m, got [" << size[0] << ", "
        << size[1] << ", " << size[2] << "]";
      Fail(s.str());
    }
    // Row-major 4x4: the rotation is the top-left 3x3. The translation column is ignored (several shipped
    // boxes have a wrong one; `center` is authoritative), and so is the bottom row.
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) box.R_world_box(r, c) = m[static_cast<std::size_t>(4 * r + c)];
    }
    if (!IsRotation(box.R_world_box, 1e-4)) {
      Fail(LineOf(node["orientation"]) + where +
           ": key 'orientation': the top-left 3x3 is not a rotation (orthonormal, determinant +1)");
    }
    return box;
  }

  // A sequence of exactly `count` finite numbers under `key`.
  std::vector<double> Numbers(const YAML::Node& box, const char* key, std::size_t count,
                              const std::string& where) const {
    const YAML::Node node = box[key];
    const std::string at = where + ": key '" + key + "'";
    if (!node) Fail(LineOf(box) + at + " is missing");
    if (!node.IsSequence() || node.size() != count) {
      Fail(LineOf(node) + at + ": expected a list of " + std::to_string(count) + " numbers" +
           (node.IsSequence() ? ", got " + std::to_string(node.size()) : std::string()));
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i) {
      const YAML::Node item = node[i];
      const auto value = item.IsScalar() ? ParseFiniteDouble(item.Scalar()) : std::nullopt;
      if (!value) {
        Fail(LineOf(item) + at + ": item " + std::to_string(i) + " is '" + (item.IsScalar() ? item.Scalar() : "?") +
             "', expected a finite number");
      }
      values.push_back(*value);
    }
    return values;
  }

  std::string_view text_;
  const std::string& source_;
};

}  // namespace

Expected<std::vector<OrientedBox>> ParseCaricBoxes(std::string_view text, const std::string& source) {
  return Capture([&] { return BoxParser(text, source).Parse(); });
}

Expected<std::vector<OrientedBox>> LoadCaricBoxes(const std::filesystem::path& path) {
  auto text = ReadFile(path, std::size_t{1} << 26);
  if (!text) return text.error();
  return ParseCaricBoxes(*text, path.string());
}

}  // namespace si
