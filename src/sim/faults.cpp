#include "sim/faults.h"

#include <algorithm>
#include <cmath>

#include "sim/model.h"
#include "sim/state.h"

namespace si::sim {
namespace {

bool Known(const std::vector<std::string>& nodes, const std::string& name) {
  return std::find(nodes.begin(), nodes.end(), name) != nodes.end();
}

Status CheckInterval(const std::string& what, double from_s, double to_s) {
  if (!std::isfinite(from_s) || from_s < 0.0) return Error{what + ": start time must be a finite number >= 0 s"};
  if (std::isnan(to_s) || to_s < from_s) return Error{what + ": end time must not be before the start time"};
  return Ok{};
}

}  // namespace

Status ValidateFaults(const FaultSchedule& faults, const std::vector<std::string>& nodes) {
  for (std::size_t i = 0; i < faults.kills.size(); ++i) {
    const VehicleKill& k = faults.kills[i];
    const std::string what = "kill " + std::to_string(i + 1);
    if (!Known(nodes, k.vehicle) || k.vehicle == "gcs") return Error{what + ": no vehicle named '" + k.vehicle + "'"};
    if (!std::isfinite(k.time_s) || k.time_s < 0.0) return Error{what + ": time must be a finite number >= 0 s"};
  }
  for (std::size_t i = 0; i < faults.link_cuts.size(); ++i) {
    const LinkCut& c = faults.link_cuts[i];
    const std::string what = "link cut " + std::to_string(i + 1);
    if (!Known(nodes, c.a)) return Error{what + ": no node named '" + c.a + "'"};
    if (!c.b.empty() && !Known(nodes, c.b)) return Error{what + ": no node named '" + c.b + "'"};
    if (c.a == c.b) return Error{what + ": a node has no link to itself"};
    if (auto s = CheckInterval(what, c.from_s, c.to_s); !s) return s;
  }
  for (std::size_t i = 0; i < faults.lidar_outages.size(); ++i) {
    const LidarOutage& o = faults.lidar_outages[i];
    const std::string what = "lidar outage " + std::to_string(i + 1);
    if (!Known(nodes, o.vehicle) || o.vehicle == "gcs") return Error{what + ": no vehicle named '" + o.vehicle + "'"};
    if (auto s = CheckInterval(what, o.from_s, o.to_s); !s) return s;
  }
  return Ok{};
}

bool LinkCutAt(const FaultSchedule& faults, const std::string& a, const std::string& b, double t_s) {
  for (const LinkCut& c : faults.link_cuts) {
    if (t_s < c.from_s || t_s >= c.to_s) continue;
    const bool touches = c.a == a || c.a == b;
    if (!touches) continue;
    if (c.b.empty()) return true;
    if ((c.a == a && c.b == b) || (c.a == b && c.b == a)) return true;
  }
  return false;
}

bool LidarStoppedAt(const FaultSchedule& faults, const std::string& vehicle, double t_s) {
  for (const LidarOutage& o : faults.lidar_outages) {
    if (o.vehicle == vehicle && t_s >= o.from_s && t_s < o.to_s) return true;
  }
  return false;
}

void ApplyFaults(const Model& model, State& state) {
  const FaultSchedule& faults = model.config.faults;
  if (faults.empty() || !state.started()) return;
  const Tick now = state.tick - state.start_tick;
  const double t = state.mission_time_s();
  const auto at = [&](double t_s) { return std::isfinite(t_s) && SecondsToTicks(t_s) == now; };
  for (const VehicleKill& k : faults.kills) {
    if (!at(k.time_s)) continue;
    for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
      VehicleSimState& v = state.vehicles[i];
      if (model.vehicles[i].spawn.name != k.vehicle || !v.alive) continue;
      v.alive = false;
      v.result.killed_by_fault = true;
      state.faults.push_back(FaultEvent{t, "kill " + k.vehicle});
    }
  }
  for (const LinkCut& c : faults.link_cuts) {
    const std::string what = c.b.empty() ? "links of " + c.a : "link " + c.a + " - " + c.b;
    if (at(c.from_s)) state.faults.push_back(FaultEvent{t, what + " cut"});
    if (at(c.to_s)) state.faults.push_back(FaultEvent{t, what + " restored"});
  }
  for (const LidarOutage& o : faults.lidar_outages) {
    if (at(o.from_s)) state.faults.push_back(FaultEvent{t, "lidar of " + o.vehicle + " stopped"});
    if (at(o.to_s)) state.faults.push_back(FaultEvent{t, "lidar of " + o.vehicle + " back"});
  }
}

}  // namespace si::sim
