#include "scenario/caric/launch_file.h"

#include <tinyxml2.h>

#include <map>
#include <optional>
#include <set>

#include "core/file.h"
#include "core/parse.h"

namespace si {
namespace {

using tinyxml2::XMLElement;

// Spawn height of every UAV body origin (docs/caric-rules.md §12).
constexpr double kUavSpawnZ_m = 0.1;

// The file name at the end of an include's `file` attribute, e.g. "spawn_uav.launch" for
// "$(find caric_mission)/launch/spawn_uav.launch".
std::string_view FileName(std::string_view file) {
  const auto slash = file.find_last_of('/');
  return slash == std::string_view::npos ? file : file.substr(slash + 1);
}

class LaunchParser {
 public:
  LaunchParser(std::string_view xml, const std::string& source) : xml_(xml), source_(source) {}

  CaricLaunch Parse() {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml_.data(), xml_.size()) != tinyxml2::XML_SUCCESS) {
      Fail(doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr());
    }
    const XMLElement* root = doc.RootElement();
    if (root == nullptr || std::string_view(root->Name()) != "launch") {
      Fail(root == nullptr ? 1 : root->GetLineNum(), "expected a <launch> root element");
    }
    Visit(root);
    if (launch_.vehicles.empty()) Fail("no UAV: expected at least one <include file=\".../spawn_uav.launch\">");
    if (!gcs_line_) Fail("no GCS: expected one <include file=\".../spawn_gcs.launch\">");
    if (!duration_line_) Fail("no <param name=\"mission_duration\" value=\"...\"/> (the mission time limit)");
    return launch_;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const { throw InputError(source_ + ": " + what); }
  [[noreturn]] void Fail(int line, const std::string& what) const {
    Fail("line " + std::to_string(line) + ": " + what);
  }

  void Visit(const XMLElement* element) {
    const std::string_view name = element->Name();
    if (name == "include") {
      const char* file = element->Attribute("file");
      const std::string_view base = file == nullptr ? std::string_view() : FileName(file);
      if (base == "spawn_uav.launch" && Enabled(element)) AddUav(element);
      if (base == "spawn_gcs.launch" && Enabled(element)) AddGcs(element);
    } else if (name == "param") {
      const char* param = element->Attribute("name");
      if (param != nullptr && std::string_view(param) == "mission_duration" && Enabled(element)) {
        AddDuration(element);
      }
    }
    for (const XMLElement* child = element->FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement()) {
      Visit(child);
    }
  }

  // roslaunch's if/unless on the element or an enclosing one. Literal values are evaluated; a
  // substitution cannot be, and is an error rather than a guess.
  bool Enabled(const XMLElement* element) const {
    for (const XMLElement* e = element; e != nullptr; e = e->Parent() ? e->Parent()->ToElement() : nullptr) {
      for (const char* attribute : {"if", "unless"}) {
        const char* value = e->Attribute(attribute);
        if (value == nullptr) continue;
        const std::string_view v = Trim(value);
        bool truth = false;
        if (v == "true" || v == "True" || v == "1") {
          truth = true;
        } else if (!(v == "false" || v == "False" || v == "0")) {
          Fail(e->GetLineNum(), std::string("<") + e->Name() + " " + attribute + "=\"" + value +
                                    "\">: only literal true/false conditions can be evaluated here");
        }
        if (truth != (std::string_view(attribute) == "if")) return false;
      }
    }
    return true;
  }

  // The include's <arg name=... value=...> children (`default` when there is no `value`).
  std::map<std::string, std::string> Args(const XMLElement* include, const std::string& what) const {
    std::map<std::string, std::string> args;
    for (const XMLElement* arg = include->FirstChildElement("arg"); arg != nullptr;
         arg = arg->NextSiblingElement("arg")) {
      const char* name = arg->Attribute("name");
      const char* value = arg->Attribute("value") != nullptr ? arg->Attribute("value") : arg->Attribute("default");
      if (name == nullptr) Fail(arg->GetLineNum(), what + ": an <arg> has no name");
      if (value == nullptr) Fail(arg->GetLineNum(), what + ": arg '" + name + "' has no value");
      if (!args.emplace(name, value).second) Fail(arg->GetLineNum(), what + ": arg '" + name + "' appears twice");
    }
    return args;
  }

  std::string Text(const XMLElement* include, const std::map<std::string, std::string>& args, const std::string& key,
                   const std::string& what) const {
    const auto it = args.find(key);
    if (it == args.end()) Fail(include->GetLineNum(), what + ": missing <arg name=\"" + key + "\" value=\"...\"/>");
    return std::string(Trim(it->second));
  }

  double Number(const XMLElement* include, const std::map<std::string, std::string>& args, const std::string& key,
                const std::string& what) const {
    const std::string text = Text(include, args, key, what);
    const auto value = ParseFiniteDouble(text);
    if (!value) Fail(include->GetLineNum(), what + ": arg '" + key + "' is '" + text + "', expected a number");
    return *value;
  }

  void AddUav(const XMLElement* include) {
    const std::string what = "spawn_uav.launch include";
    const auto args = Args(include, what);
    VehicleSpawn spawn;
    spawn.name = Text(include, args, "namespace", what);
    if (spawn.name.empty()) Fail(include->GetLineNum(), what + ": arg 'namespace' is empty");
    const std::string role = Text(include, args, "role", what);
    if (role == "explorer") {
      spawn.role = Role::kExplorer;
    } else if (role == "photographer") {
      spawn.role = Role::kPhotographer;
    } else {
      Fail(include->GetLineNum(),
           what + " '" + spawn.name + "': unknown role '" + role + "', expected explorer or photographer");
    }
    spawn.position_m =
        Vec3(Number(include, args, "start_x", what), Number(include, args, "start_y", what), kUavSpawnZ_m);
    spawn.yaw_rad = 0.0;
    if (!names_.insert(spawn.name).second) {
      Fail(include->GetLineNum(), what + ": namespace '" + spawn.name + "' is spawned twice");
    }
    launch_.vehicles.push_back(spawn);
  }

  void AddGcs(const XMLElement* include) {
    const std::string what = "spawn_gcs.launch include";
    if (gcs_line_) {
      Fail(include->GetLineNum(), "a second GCS (the first is spawned at line " + std::to_string(*gcs_line_) + ")");
    }
    const auto args = Args(include, what);
    launch_.gcs_position_m =
        Vec3(Number(include, args, "x", what), Number(include, args, "y", what), Number(include, args, "z", what));
    gcs_line_ = include->GetLineNum();
  }

  void AddDuration(const XMLElement* param) {
    if (duration_line_) {
      Fail(param->GetLineNum(),
           "a second mission_duration param (the first is at line " + std::to_string(*duration_line_) + ")");
    }
    const char* text = param->Attribute("value");
    if (text == nullptr) Fail(param->GetLineNum(), "param mission_duration has no value attribute");
    const auto value = ParseFiniteDouble(text);
    if (!value || *value <= 0.0) {
      Fail(param->GetLineNum(), std::string("param mission_duration is '") + text + "', expected seconds > 0");
    }
    launch_.mission_duration_s = *value;
    duration_line_ = param->GetLineNum();
  }

  std::string_view xml_;
  const std::string& source_;
  CaricLaunch launch_;
  std::set<std::string> names_;
  std::optional<int> gcs_line_;
  std::optional<int> duration_line_;
};

}  // namespace

Expected<CaricLaunch> ParseCaricLaunch(std::string_view xml, const std::string& source) {
  return Capture([&] { return LaunchParser(xml, source).Parse(); });
}

Expected<CaricLaunch> LoadCaricLaunch(const std::filesystem::path& path) {
  auto xml = ReadFile(path, std::size_t{1} << 26);
  if (!xml) return xml.error();
  return ParseCaricLaunch(*xml, path.string());
}

}  // namespace si
