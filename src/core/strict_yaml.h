#pragma once
// A YAML mapping read strictly, for every YAML file this project reads: each key must be consumed, so
// leftovers are unknown keys; errors name the file, the line and the dotted key path.

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/math.h"

namespace si {

class StrictYamlMap {
 public:
  // Throws InputError if `node` is not a mapping. `path` is the key path of the node ("" at the top).
  StrictYamlMap(YAML::Node node, std::string file, std::string path);

  [[nodiscard]] bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node Required(const std::string& key);
  YAML::Node Optional(const std::string& key);

  double Number(const std::string& key, bool required, double fallback);
  // An optional whole number with |value| <= 1e9 (else an error naming the key), or the fallback.
  int Integer(const std::string& key, int fallback);
  Vec3 Vector(const std::string& key, bool required, const Vec3& fallback);
  std::string String(const std::string& key, bool required, const std::string& fallback);
  bool Bool(const std::string& key, bool fallback);

  std::vector<double> Numbers(const YAML::Node& value, const std::string& what, std::size_t count) const;
  double ToNumber(const YAML::Node& value, const std::string& what) const;

  // Throws for the first key that nothing consumed.
  void Finish() const;

  [[nodiscard]] InputError Fail(const YAML::Node& at, const std::string& what) const;
  [[nodiscard]] std::string Join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

// Reads and parses a YAML file (at most 64 MiB); throws InputError naming the file and line.
YAML::Node LoadYamlFile(const std::string& file);
// Parses YAML text that came from `file` (errors name it and the line, as LoadYamlFile's do).
YAML::Node ParseYamlText(const std::string& text, const std::string& file);

// A config file read by `parse(root_node, file_name)` (which throws InputError on bad input), or the
// error naming the file and line: the strategies' and the fault schedule's loaders are this.
template <class Parse>
auto LoadYamlConfig(const std::string& file, Parse&& parse) {
  return Capture([&] { return parse(LoadYamlFile(file), file); });
}
// The same for YAML text that came from `file`.
template <class Parse>
auto ParseYamlConfig(const std::string& text, const std::string& file, Parse&& parse) {
  return Capture([&] { return parse(ParseYamlText(text, file), file); });
}

// Calls fn(item_map, index) for each mapping in the list `list` found under `key` of `parent`.
template <class Fn>
void ForEachYamlItem(StrictYamlMap& parent, const YAML::Node& list, const std::string& key, Fn&& fn) {
  if (!list.IsSequence()) throw parent.Fail(list, "key '" + parent.Join(key) + "': expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    StrictYamlMap item(list[i], parent.file(), parent.Join(key) + "[" + std::to_string(i) + "]");
    fn(item, i);
    item.Finish();
  }
}

}  // namespace si
