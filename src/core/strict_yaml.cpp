#include "core/strict_yaml.h"

#include <cmath>

#include "core/file.h"

namespace si {

StrictYamlMap::StrictYamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap())
    throw Fail(node_,
               (path_.empty() ? std::string("the file") : "key '" + path_ + "'") + ": expected a mapping of keys");
}

YAML::Node StrictYamlMap::Required(const std::string& key) {
  YAML::Node value = node_[key];
  if (!value) throw Fail(node_, "missing required key '" + Join(key) + "'");
  used_.insert(key);
  return value;
}

YAML::Node StrictYamlMap::Optional(const std::string& key) {
  used_.insert(key);
  return node_[key];
}

double StrictYamlMap::Number(const std::string& key, bool required, double fallback) {
  YAML::Node value = required ? Required(key) : Optional(key);
  if (!value) return fallback;
  return ToNumber(value, Join(key));
}

int StrictYamlMap::Integer(const std::string& key, int fallback) {
  const double v = Number(key, false, fallback);
  if (std::floor(v) != v || std::abs(v) > 1e9) throw Fail(Required(key), "key '" + Join(key) + "': expected an integer");
  return static_cast<int>(v);
}

Vec3 StrictYamlMap::Vector(const std::string& key, bool required, const Vec3& fallback) {
  YAML::Node value = required ? Required(key) : Optional(key);
  if (!value) return fallback;
  const auto numbers = Numbers(value, Join(key), 3);
  return Vec3(numbers[0], numbers[1], numbers[2]);
}

std::string StrictYamlMap::String(const std::string& key, bool required, const std::string& fallback) {
  YAML::Node value = required ? Required(key) : Optional(key);
  if (!value) return fallback;
  if (!value.IsScalar()) throw Fail(value, "key '" + Join(key) + "': expected a text value");
  return value.Scalar();
}

bool StrictYamlMap::Bool(const std::string& key, bool fallback) {
  YAML::Node value = Optional(key);
  if (!value) return fallback;
  bool result = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, result)) {
    throw Fail(value, "key '" + Join(key) + "': expected true or false");
  }
  return result;
}

std::vector<double> StrictYamlMap::Numbers(const YAML::Node& value, const std::string& what, std::size_t count) const {
  if (!value.IsSequence() || value.size() != count) {
    throw Fail(value, "key '" + what + "': expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> numbers;
  for (std::size_t i = 0; i < count; ++i) numbers.push_back(ToNumber(value[i], what));
  return numbers;
}

double StrictYamlMap::ToNumber(const YAML::Node& value, const std::string& what) const {
  double number = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, number) || !std::isfinite(number)) {
    throw Fail(value, "key '" + what + "': expected a finite number");
  }
  return number;
}

void StrictYamlMap::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!used_.count(key)) throw Fail(entry.first, "unknown key '" + Join(key) + "'");
  }
}

InputError StrictYamlMap::Fail(const YAML::Node& at, const std::string& what) const {
  const auto mark = at.Mark();
  std::string where = file_;
  if (!mark.is_null()) where += ": line " + std::to_string(mark.line + 1);
  return InputError(where + ": " + what);
}

YAML::Node ParseYamlText(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": line " + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(file + ": the file is empty");
  return root;
}

YAML::Node LoadYamlFile(const std::string& file) {
  auto text = ReadFile(file, std::size_t{64} << 20);
  if (!text) throw InputError(text.error().message);
  return ParseYamlText(*text, file);
}

}  // namespace si
