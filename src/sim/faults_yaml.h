#pragma once
// The fault schedule file of `swarm-inspect run --faults FILE`, read strictly (unknown keys are
// errors naming the file, line and key):
//
//   format_version: 1
//   faults:
//     - {kind: kill, vehicle: changi, time_s: 225}
//     - {kind: cut_links, vehicle: changi, from_s: 20, to_s: 220}               # every link of changi
//     - {kind: cut_links, vehicle: changi, other: jurong, from_s: 20, to_s: 220}  # one link
//     - {kind: stop_lidar, vehicle: jurong, from_s: 100}                        # no to_s: for good
//
// Times are mission time in seconds. Vehicle names are checked against the fleet when the mission starts.

#include <filesystem>
#include <string>

#include "core/error.h"
#include "sim/faults.h"

namespace si::sim {

Expected<FaultSchedule> LoadFaultSchedule(const std::filesystem::path& path);
Expected<FaultSchedule> ParseFaultSchedule(const std::string& yaml_text, const std::string& file_name);

// The schedule as one JSON object (for the result's and the replay's configuration).
std::string FaultScheduleJson(const FaultSchedule& faults);

}  // namespace si::sim
