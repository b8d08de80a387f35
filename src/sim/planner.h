#pragma once
// The planner contract. Every vehicle and the GCS runs one Planner object. Each planner tick it gets an
// Observation — only what that node senses and hears — and returns a PlannerOutput. A planner never
// sees the mesh, the interest points or the other vehicles' true states; time comes in the observation.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/depth_camera.h"
#include "sim/gimbal.h"
#include "sim/lidar.h"
#include "sim/messages.h"
#include "sim/vehicle.h"
#include "world/oriented_box.h"

namespace si::sim {

enum class NodeRole { kGcs, kExplorer, kPhotographer };
const char* NodeRoleName(NodeRole role);

struct RosterEntry {
  std::string name;
  NodeRole role = NodeRole::kExplorer;
};

struct Observation {
  double time_s = 0.0;          // simulated time since the simulation started
  double mission_time_s = 0.0;  // since the mission clock started (0 before)
  double time_limit_s = 0.0;
  std::string name;
  NodeRole role = NodeRole::kExplorer;
  bool alive = true;
  VehicleState state;  // own state (the GCS: its position only)
  GimbalState gimbal;
  std::vector<LidarScan> scans;                     // new scans since the last tick (explorers)
  std::vector<DepthImage> depth_images;             // new depth images (only when the mission enables the depth camera)
  std::vector<Message> inbox;                       // messages delivered since the last tick
  const std::vector<OrientedBox>* boxes = nullptr;  // the inspection boxes, known to all from the start
  const std::vector<RosterEntry>* roster = nullptr;  // every node of the mission, GCS first
  // The inspection's desired resolution (mm per pixel), part of the mission's specification as the
  // boxes are: a frontal view at depth d gets 0.2719·d mm/px (docs/caric-rules.md §8.7).
  double r_des_mm_per_px = 0.0;
  // This node's random seed: NodeSeed(mission seed, roster index), the same at every tick. A planner
  // that randomises seeds its own generator with it, so that `--seed` varies every node's stream and
  // the same seed repeats the mission bit for bit.
  std::uint64_t seed = 0;
};

// A per-node seed from the mission's (SplitMix64 of the two): different for every node and mission
// seed, and the same on every machine.
std::uint64_t NodeSeed(std::uint64_t mission_seed, std::size_t node);

struct PlannerOutput {
  std::optional<Setpoint> setpoint;     // none: keep the last one (it times out after 0.1 s)
  std::optional<GimbalCommand> gimbal;  // none: keep the last one (it times out after 0.1 s)
  std::vector<Message> outbox;          // `from` is filled in by the simulator
  // A few words on what the planner is doing, e.g. "inspect box 2 layer 5": recorded in the replay
  // (the first 48 printable ASCII bytes) and shown by the viewer. Empty: the last one stands.
  std::string status;
};

class Planner {
 public:
  virtual ~Planner() = default;
  // How often Tick is called; a multiple of the 2.5 ms physics step is used (rounded).
  [[nodiscard]] virtual double TickPeriod_s() const { return 0.1; }
  virtual PlannerOutput Tick(const Observation& observation) = 0;
};

// A planner that never commands anything (the GCS of strategies that need none).
class IdlePlanner final : public Planner {
 public:
  PlannerOutput Tick(const Observation&) override { return {}; }
};

// Makes the planner of one node (the GCS is roster entry 0). An error aborts the mission start.
// Every strategy hands one to the mission (sim/mission.h); sim/role_factory.h makes the usual kind.
using PlannerFactory = std::function<Expected<std::unique_ptr<Planner>>(const RosterEntry& node)>;

}  // namespace si::sim
