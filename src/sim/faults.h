#pragma once
// Faults injected into a mission (issue 7's `--faults`): a vehicle killed at a time, the links of a
// vehicle (or between two nodes) cut for an interval, a lidar stopped for an interval. Times are
// mission time in seconds. The simulator applies them; planners only see their consequences (no
// messages, no scans, a dead teammate that stops reporting).

#include <limits>
#include <string>
#include <vector>

#include "core/error.h"

namespace si::sim {

struct VehicleKill {
  std::string vehicle;
  double time_s = 0.0;
};

// `a` and `b` are node names ("gcs" is the ground station); an empty `b` cuts every link of `a`.
struct LinkCut {
  std::string a;
  std::string b;
  double from_s = 0.0;
  double to_s = std::numeric_limits<double>::infinity();
};

struct LidarOutage {
  std::string vehicle;
  double from_s = 0.0;
  double to_s = std::numeric_limits<double>::infinity();
};

struct FaultSchedule {
  std::vector<VehicleKill> kills;
  std::vector<LinkCut> link_cuts;
  std::vector<LidarOutage> lidar_outages;

  [[nodiscard]] bool empty() const { return kills.empty() && link_cuts.empty() && lidar_outages.empty(); }
};

// Every name must be a node of the mission (`nodes`, the GCS included), times finite and >= 0
// (interval ends may be +inf), intervals not reversed. Errors name the fault by kind and index.
Status ValidateFaults(const FaultSchedule& faults, const std::vector<std::string>& nodes);

// True when the link between nodes named `a` and `b` is cut at mission time `t_s`.
bool LinkCutAt(const FaultSchedule& faults, const std::string& a, const std::string& b, double t_s);
// True when the lidar of `vehicle` is stopped at mission time `t_s`.
bool LidarStoppedAt(const FaultSchedule& faults, const std::string& vehicle, double t_s);

struct Model;
struct State;

// The faults of the model's schedule at the state's tick (once the mission clock runs): kills take
// effect here; link cuts and lidar outages are applied where links and scans are made (UpdateTopology,
// CastLidars) and only recorded here, when they begin and end.
void ApplyFaults(const Model& model, State& state);

}  // namespace si::sim
