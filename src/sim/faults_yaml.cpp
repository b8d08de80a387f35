#include "sim/faults_yaml.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/strict_yaml.h"

namespace si::sim {
namespace {

constexpr int kFaultsFormatVersion = 1;

FaultSchedule ParseNode(const YAML::Node& root, const std::string& file) {
  StrictYamlMap top(root, file, "");
  const YAML::Node version = top.Required("format_version");
  if (top.ToNumber(version, "format_version") != kFaultsFormatVersion) {
    throw top.Fail(version, "format_version " + version.Scalar() + " is not supported (this build reads " +
                                std::to_string(kFaultsFormatVersion) + ")");
  }
  FaultSchedule faults;
  ForEachYamlItem(top, top.Required("faults"), "faults", [&](StrictYamlMap& item, std::size_t) {
    const YAML::Node kind_node = item.Required("kind");
    const std::string kind = item.String("kind", true, "");
    const std::string vehicle = item.String("vehicle", true, "");
    const auto interval = [&](double& from_s, double& to_s) {
      from_s = item.Number("from_s", true, 0.0);
      to_s = item.Has("to_s") ? item.Number("to_s", true, 0.0) : std::numeric_limits<double>::infinity();
      if (from_s < 0.0) throw item.Fail(item.Required("from_s"), "key '" + item.Join("from_s") + "': must be >= 0");
      if (to_s < from_s) throw item.Fail(item.Required("to_s"), "key '" + item.Join("to_s") + "': before from_s");
    };
    if (kind == "kill") {
      const double t = item.Number("time_s", true, 0.0);
      if (t < 0.0) throw item.Fail(item.Required("time_s"), "key '" + item.Join("time_s") + "': must be >= 0");
      faults.kills.push_back({vehicle, t});
    } else if (kind == "cut_links") {
      LinkCut c;
      c.a = vehicle;
      c.b = item.String("other", false, "");
      interval(c.from_s, c.to_s);
      faults.link_cuts.push_back(c);
    } else if (kind == "stop_lidar") {
      LidarOutage o;
      o.vehicle = vehicle;
      interval(o.from_s, o.to_s);
      faults.lidar_outages.push_back(o);
    } else {
      throw item.Fail(kind_node, "key '" + item.Join("kind") + "': '" + kind +
                                     "' is not a fault kind (kill, cut_links, stop_lidar)");
    }
  });
  top.Finish();
  return faults;
}

nlohmann::json End(double t_s) { return std::isfinite(t_s) ? nlohmann::json(t_s) : nlohmann::json(nullptr); }

}  // namespace

Expected<FaultSchedule> LoadFaultSchedule(const std::filesystem::path& path) {
  return LoadYamlConfig(path.string(), ParseNode);
}

Expected<FaultSchedule> ParseFaultSchedule(const std::string& yaml_text, const std::string& file_name) {
  return ParseYamlConfig(yaml_text, file_name, ParseNode);
}

std::string FaultScheduleJson(const FaultSchedule& faults) {
  nlohmann::json j;
  j["kills"] = nlohmann::json::array();
  for (const auto& k : faults.kills) j["kills"].push_back({{"vehicle", k.vehicle}, {"time_s", k.time_s}});
  j["link_cuts"] = nlohmann::json::array();
  for (const auto& c : faults.link_cuts) {
    j["link_cuts"].push_back({{"vehicle", c.a}, {"other", c.b}, {"from_s", c.from_s}, {"to_s", End(c.to_s)}});
  }
  j["lidar_outages"] = nlohmann::json::array();
  for (const auto& o : faults.lidar_outages) {
    j["lidar_outages"].push_back({{"vehicle", o.vehicle}, {"from_s", o.from_s}, {"to_s", End(o.to_s)}});
  }
  return j.dump();
}

}  // namespace si::sim
