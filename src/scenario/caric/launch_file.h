#pragma once
// CARIC's launch/run_<s>.launch (roslaunch XML): the UAV spawns (one spawn_uav.launch include each,
// with args namespace, role, start_x, start_y; z = 0.1, yaw 0), the GCS spawn (spawn_gcs.launch with
// x, y, z) and the mission manager's `mission_duration` param.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si {

struct CaricLaunch {
  std::vector<VehicleSpawn> vehicles;  // in file order
  Vec3 gcs_position_m = Vec3::Zero();
  double mission_duration_s = 0.0;
};

Expected<CaricLaunch> ParseCaricLaunch(std::string_view xml, const std::string& source);
Expected<CaricLaunch> LoadCaricLaunch(const std::filesystem::path& path);

}  // namespace si
