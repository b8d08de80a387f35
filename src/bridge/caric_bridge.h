#pragma once
// The simulator as CARIC's nodes see it (docs/caric-rules.md §15), without ROS: a bridge steps the
// simulator itself (sim::Step), takes each vehicle's commands as a CARIC node sends them, and
// offers at each tick what CARIC's stack would publish: odometry, lidar scans in the world frame,
// the neighbours in line of sight, the gimbal, the time left, the boxes. The ROS node (apps/ros)
// only converts these to and from messages; ppcom relays follow PpcomRouter over the simulator's
// own topology. Collisions, scoring, the mission clock and the time limit are the simulator's; the
// result is the Recorder's, as for `run`.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bridge/caric_commands.h"
#include "bridge/ppcom_router.h"
#include "core/error.h"
#include "scenario/scenario.h"
#include "sim/lidar.h"
#include "sim/mission_config.h"
#include "sim/model.h"
#include "sim/recorder.h"
#include "sim/result.h"
#include "sim/state.h"
#include "sim/step.h"

namespace si::bridge {

// nav_msgs/Odometry of /<n>/ground_truth/odometry, frame `world`.
struct Odometry {
  double stamp_s = 0.0;  // simulated time
  Vec3 position_m = Vec3::Zero();
  Quaternion orientation;
  Vec3 linear_velocity_B_mps = Vec3::Zero();  // twist in the body frame, as RotorS publishes it
  Vec3 angular_velocity_B_rps = Vec3::Zero();
};

// One point of /<n>/nbr_odom_cloud: a node in line of sight (or the vehicle itself), world frame.
struct NeighbourRow {
  std::size_t node = 0;  // roster index (the point's intensity): 0 the GCS, i + 1 vehicle i
  double stamp_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  Quaternion orientation;
  Vec3 velocity_W_mps = Vec3::Zero();
  Vec3 angular_velocity_W_rps = Vec3::Zero();
};

// CARIC's controllers take commands through a ROS queue of this depth: more arriving on one topic
// between two ticks is a flood (the latest is flown, as there; the bridge counts it and warns once).
inline constexpr std::size_t kCommandQueueDepth = 10;

// Per vehicle: what its node commanded and what the bridge could not honour.
struct CommandCounters {
  std::size_t trajectories = 0;           // accepted
  std::size_t gimbal_commands = 0;        // accepted
  std::size_t rejected = 0;               // malformed trajectories and gimbal commands (each also a warning)
  std::size_t superseded = 0;             // accepted, then replaced by a later one before their tick: never flown
  std::size_t flood_ticks = 0;            // ticks before which more than kCommandQueueDepth arrived on one topic
  std::size_t ticks_commanded = 0;        // ticks stepped alive since its first accepted setpoint
  std::size_t ticks_without_command = 0;  // of those, with no accepted setpoint in the last 0.1 s
  // When the vehicle was lost (a collision, or a fault of the schedule): how old its node's last
  // accepted setpoint was then (none: never commanded), and that setpoint as the replay shows it. Says
  // whether it flew where its node sent it or was holding because the node had gone quiet.
  std::optional<double> lost_at_s;  // mission time, as the collisions of the result
  std::optional<double> command_age_at_loss_s;
  std::string command_at_loss;
};

class CaricBridge {
 public:
  // The replay (optional) is written as the mission runs, as by `run`.
  static Expected<std::unique_ptr<CaricBridge>> Make(const Scenario& scenario, const sim::MissionConfig& config,
                                                     sim::ReplayWriter* replay = nullptr,
                                                     sim::ProgressCallback progress = {});

  [[nodiscard]] const sim::Model& model() const { return *model_; }
  [[nodiscard]] const sim::State& state() const { return state_; }
  [[nodiscard]] std::size_t vehicle_count() const { return model_->vehicles.size(); }
  // Roster order: "gcs", then the vehicles (explorers first).
  [[nodiscard]] const std::vector<std::string>& node_names() const { return router_.nodes(); }
  [[nodiscard]] PpcomRouter& ppcom() { return router_; }

  // A node's commands, applied at the next tick. A malformed one is counted, named in a warning of the
  // result (at most a few per vehicle), and dropped: the vehicle keeps its last command. Of several
  // arriving before one tick, the latest is flown and the others count as superseded.
  void Trajectory(std::size_t vehicle, const TrajectoryCommand& command);
  void Gimbal(std::size_t vehicle, const GimbalTwist& twist);

  // A message `source` (a roster name) published on a ppcom topic it registered: counted as the
  // simulator counts a planner's message, once however many it reaches (the result's comm_bytes, and
  // comm_bytes_sent and messages_sent of a vehicle). Ignored for an unknown or dead source.
  void CountPpcomSent(const std::string& source, std::size_t bytes);

  // One 2.5 ms tick.
  void Step();
  // The time limit has passed (the mission clock started at the first take-off).
  [[nodiscard]] bool Done() const;
  [[nodiscard]] double time_s() const;

  // What the nodes see now.
  [[nodiscard]] Odometry OdometryOf(std::size_t vehicle) const;
  // The vehicle itself and every node linked to it, in roster order (dead vehicles are never linked).
  [[nodiscard]] std::vector<NeighbourRow> NeighboursOf(std::size_t vehicle) const;
  [[nodiscard]] const sim::GimbalState& GimbalOf(std::size_t vehicle) const { return state_.vehicles[vehicle].gimbal; }
  [[nodiscard]] bool Alive(std::size_t vehicle) const { return state_.vehicles[vehicle].alive; }
  // The mission time left (the whole limit before the clock starts, 0 after the end).
  [[nodiscard]] double TimeLeft_s() const;
  // The lidar scans delivered to the vehicle since the last call.
  [[nodiscard]] std::vector<sim::LidarScan> TakeScans(std::size_t vehicle);
  // The topology was recomputed at the tick just stepped (50 Hz): the neighbour clouds are due.
  [[nodiscard]] bool TopologyTick() const;
  // The nodes alive now, in roster order (the GCS always).
  [[nodiscard]] std::vector<bool> AliveNodes() const;
  [[nodiscard]] const CommandCounters& counters(std::size_t vehicle) const { return counters_[vehicle]; }

  // The mission's result as `run` writes it; `wall_time_s` is the caller's.
  [[nodiscard]] sim::MissionResult Result(double wall_time_s);

 private:
  CaricBridge(std::shared_ptr<const sim::Model> model, std::vector<std::string> names, sim::ReplayWriter* replay,
              sim::ProgressCallback progress);
  void Reject(std::size_t vehicle, const std::string& what, const std::string& why);
  void Warn(std::size_t vehicle, const std::string& what);

  std::shared_ptr<const sim::Model> model_;
  sim::State state_;
  sim::Recorder recorder_;
  PpcomRouter router_;
  sim::Inputs pending_;                             // the commands for the next tick, one NodeInput per roster node
  std::vector<std::vector<sim::LidarScan>> scans_;  // per vehicle, not taken yet
  std::vector<CommandCounters> counters_;
  struct Arrivals {
    std::size_t trajectories = 0, gimbal_commands = 0;  // accepted since the last tick
  };
  std::vector<Arrivals> arrivals_;   // per vehicle
  std::vector<std::size_t> warned_;  // per vehicle, warnings kept in the result
  std::vector<std::string> warnings_;
};

// A box's 8 corners in CARIC's order, the one its nodes read: the bottom face (box frame -z) counter-
// clockwise from the (-x, -y) corner, then the top face above it. So v1 - v0 is the box's x edge,
// v3 - v0 its y edge and v4 - v0 its z edge (the reference baseline takes the box's axes and sizes
// from exactly these, and its faces from {0,1,4,5} = -y, {1,2,5,6} = +x, ...). Not OrientedBox::
// Corners' order (the bits of the index).
std::array<Vec3, 8> CaricCorners(const OrientedBox& box);
// The 8 corners of every box, box after box (/gcs/bounding_box_vertices), in CaricCorners' order.
std::vector<Vec3> BoxVertices(const Scenario& scenario);

// The quaternion of R = Rz(yaw) Ry(pitch) Rx(roll).
Quaternion QuaternionOf(double yaw_rad, double pitch_rad, double roll_rad);

}  // namespace si::bridge
