#include "bridge/caric_bridge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "sim/replay.h"
#include "sim/step.h"

namespace si::bridge {
namespace {

// Warnings about one vehicle's commands (malformed, floods) kept in the result; the rest are only counted.
constexpr std::size_t kWarningsPerVehicle = 5;

// What the node commanded, as the vehicle's status in the replay (the node's planner runs outside the
// simulator, so this is all the replay can say of it): "p x y z" for a position, then "v vx vy vz" when
// a velocity is set too, or alone for a pure velocity command, "a ax ay az" for an acceleration alone,
// "hold" for all zero (sim::VehicleDynamics' rules).
std::string CommandStatus(const sim::Setpoint& s) {
  char text[sim::kMaxStatusBytes + 1] = {};
  int n = 0;
  if (s.position_m.norm() >= 0.01) {
    n = std::snprintf(text, sizeof text, "p %.1f %.1f %.1f ", s.position_m.x(), s.position_m.y(), s.position_m.z());
  }
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof text && s.velocity_mps.norm() >= 0.01) {
    std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), "v %.2f %.2f %.2f", s.velocity_mps.x(),
                  s.velocity_mps.y(), s.velocity_mps.z());
  }
  if (n == 0 && s.velocity_mps.norm() < 0.01 && s.acceleration_mps2.norm() >= 0.01) {
    std::snprintf(text, sizeof text, "a %.2f %.2f %.2f", s.acceleration_mps2.x(), s.acceleration_mps2.y(),
                  s.acceleration_mps2.z());
  }
  std::string out(text);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out.empty() ? std::string("hold") : out;  // all zero: the simulator holds
}

}  // namespace

Quaternion QuaternionOf(double yaw_rad, double pitch_rad, double roll_rad) {
  const double cy = std::cos(0.5 * yaw_rad), sy = std::sin(0.5 * yaw_rad);
  const double cp = std::cos(0.5 * pitch_rad), sp = std::sin(0.5 * pitch_rad);
  const double cr = std::cos(0.5 * roll_rad), sr = std::sin(0.5 * roll_rad);
  Quaternion q;
  q.w = cr * cp * cy + sr * sp * sy;
  q.x = sr * cp * cy - cr * sp * sy;
  q.y = cr * sp * cy + sr * cp * sy;
  q.z = cr * cp * sy - sr * sp * cy;
  return q;
}

std::array<Vec3, 8> CaricCorners(const OrientedBox& box) {
  // OrientedBox::Corners numbers corners by the bits of (x, y, z); going round a face counter-
  // clockwise from (-, -) visits bits 0, 1, 3, 2.
  constexpr std::size_t kFromBits[8] = {0, 1, 3, 2, 4, 5, 7, 6};
  const std::array<Vec3, 8> bits = box.Corners();
  std::array<Vec3, 8> corners;
  for (std::size_t k = 0; k < 8; ++k) corners[k] = bits[kFromBits[k]];
  return corners;
}

std::vector<Vec3> BoxVertices(const Scenario& scenario) {
  std::vector<Vec3> out;
  for (const OrientedBox& box : scenario.boxes()) {
    for (const Vec3& c : CaricCorners(box)) out.push_back(c);
  }
  return out;
}

Expected<std::unique_ptr<CaricBridge>> CaricBridge::Make(const Scenario& scenario, const sim::MissionConfig& config,
                                                         sim::ReplayWriter* replay, sim::ProgressCallback progress) {
  auto model = sim::MakeModel(scenario, config);
  if (!model) return model.error();
  std::vector<std::string> names;
  for (const sim::RosterEntry& e : (*model)->roster) names.push_back(e.name);
  return std::unique_ptr<CaricBridge>(
      new CaricBridge(std::move(*model), std::move(names), replay, std::move(progress)));
}

CaricBridge::CaricBridge(std::shared_ptr<const sim::Model> model, std::vector<std::string> names,
                         sim::ReplayWriter* replay, sim::ProgressCallback progress)
    : model_(std::move(model)),
      state_(sim::MakeInitialState(*model_)),
      recorder_(*model_, std::move(progress), replay),
      router_(std::move(names)),
      scans_(model_->vehicles.size()),
      counters_(model_->vehicles.size()),
      arrivals_(model_->vehicles.size()),
      warned_(model_->vehicles.size(), 0) {
  pending_.nodes.resize(model_->roster.size());
}

void CaricBridge::Warn(std::size_t vehicle, const std::string& what) {
  if (++warned_[vehicle] <= kWarningsPerVehicle) {
    warnings_.push_back("vehicle '" + model_->roster[vehicle + 1].name + "': " + what);
  }
}

void CaricBridge::Reject(std::size_t vehicle, const std::string& what, const std::string& why) {
  ++counters_[vehicle].rejected;
  Warn(vehicle, what + " dropped at " + std::to_string(time_s()) + " s: " + why);
}

void CaricBridge::Trajectory(std::size_t vehicle, const TrajectoryCommand& command) {
  const Expected<sim::Setpoint> s = ToSetpoint(command);
  if (!s) return Reject(vehicle, "a trajectory", s.error().message);
  ++counters_[vehicle].trajectories;
  ++arrivals_[vehicle].trajectories;
  sim::NodeInput& input = pending_.nodes[vehicle + 1];
  if (input.setpoint) ++counters_[vehicle].superseded;
  input.setpoint = *s;
  input.status = CommandStatus(*s);
}

void CaricBridge::Gimbal(std::size_t vehicle, const GimbalTwist& twist) {
  const Expected<sim::GimbalCommand> g = ToGimbalCommand(twist);
  if (!g) return Reject(vehicle, "a gimbal command", g.error().message);
  ++counters_[vehicle].gimbal_commands;
  ++arrivals_[vehicle].gimbal_commands;
  std::optional<sim::GimbalCommand>& pending = pending_.nodes[vehicle + 1].gimbal;
  if (pending) ++counters_[vehicle].superseded;
  pending = *g;
}

void CaricBridge::Step() {
  for (std::size_t i = 0; i < arrivals_.size(); ++i) {
    const Arrivals a = std::exchange(arrivals_[i], {});
    const std::size_t most = std::max(a.trajectories, a.gimbal_commands);
    if (most <= kCommandQueueDepth) continue;
    if (++counters_[i].flood_ticks == 1) {
      Warn(i, "floods its commands: " + std::to_string(most) + " on one topic before the tick at " +
                  std::to_string(time_s()) + " s (CARIC's queue holds " + std::to_string(kCommandQueueDepth) +
                  "; the latest is flown)");
    }
  }
  sim::Inputs inputs;
  std::swap(inputs, pending_);
  pending_.nodes.resize(model_->roster.size());
  sim::Step(*model_, state_, std::move(inputs));
  for (std::size_t i = 0; i < model_->vehicles.size(); ++i) {
    const sim::VehicleSimState& v = state_.vehicles[i];
    CommandCounters& c = counters_[i];
    if (v.alive || c.lost_at_s) continue;  // alive, or its loss recorded at an earlier tick
    // The mission time of the tick just stepped, the stamp sim::Step gave the collision.
    c.lost_at_s = state_.started() ? sim::TicksToSeconds(state_.tick - 1 - state_.start_tick) : 0.0;
    if (v.setpoint) {
      c.command_age_at_loss_s = sim::TicksToSeconds(state_.tick - 1 - v.setpoint_tick);
      c.command_at_loss = v.status;
    }
  }
  recorder_.AfterStep(*model_, state_);
  for (std::size_t i = 0; i < model_->vehicles.size(); ++i) {
    const sim::VehicleSimState& v = state_.vehicles[i];
    if (!v.alive || !v.setpoint) continue;  // dead, or its node has not commanded it yet
    CommandCounters& c = counters_[i];
    ++c.ticks_commanded;
    // The tick just stepped is state_.tick - 1; the simulator holds after kCommandTimeoutTicks.
    if (state_.tick - 1 - v.setpoint_tick > sim::kCommandTimeoutTicks) ++c.ticks_without_command;
  }
  // The mailboxes: scans go to the nodes; our own message bus carries nothing here (ppcom does).
  for (std::size_t node = 0; node < state_.mailboxes.size(); ++node) {
    sim::NodeMailbox& box = state_.mailboxes[node];
    if (node > 0) {
      for (sim::LidarScan& scan : box.scans) scans_[node - 1].push_back(std::move(scan));
    }
    box = sim::NodeMailbox{};
  }
}

bool CaricBridge::Done() const {
  return state_.started() && state_.tick - 1 - state_.start_tick >= model_->limit_ticks;
}

double CaricBridge::time_s() const { return sim::TicksToSeconds(state_.tick); }

double CaricBridge::TimeLeft_s() const { return std::max(0.0, model_->time_limit_s - state_.mission_time_s()); }

Odometry CaricBridge::OdometryOf(std::size_t vehicle) const {
  const sim::VehicleState& b = state_.vehicles[vehicle].body;
  const Mat3 R = b.R_world_body();
  Odometry o;
  o.stamp_s = time_s();
  o.position_m = b.position_m;
  o.orientation = QuaternionOf(b.yaw_rad, b.pitch_rad, b.roll_rad);
  o.linear_velocity_B_mps = R.transpose() * b.velocity_mps;
  o.angular_velocity_B_rps = R.transpose() * b.angular_velocity_W_rps;
  return o;
}

std::vector<NeighbourRow> CaricBridge::NeighboursOf(std::size_t vehicle) const {
  std::vector<NeighbourRow> rows;
  const std::size_t me = vehicle + 1;
  for (std::size_t node = 0; node < model_->roster.size(); ++node) {
    const bool linked =
        node < state_.topology.size() && me < state_.topology.size() && state_.topology.Linked(me, node);
    if (node != me && !linked) continue;
    NeighbourRow row;
    row.node = node;
    row.stamp_s = time_s();
    if (node == 0) {
      row.position_m = model_->scenario->gcs_position_m();
    } else {
      const sim::VehicleState& b = state_.vehicles[node - 1].body;
      row.position_m = b.position_m;
      row.orientation = QuaternionOf(b.yaw_rad, b.pitch_rad, b.roll_rad);
      row.velocity_W_mps = b.velocity_mps;
      row.angular_velocity_W_rps = b.angular_velocity_W_rps;
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<sim::LidarScan> CaricBridge::TakeScans(std::size_t vehicle) { return std::exchange(scans_[vehicle], {}); }

bool CaricBridge::TopologyTick() const { return state_.tick > 0 && (state_.tick - 1) % sim::kTopologyPeriodTicks == 0; }

void CaricBridge::CountPpcomSent(const std::string& source, std::size_t bytes) {
  const std::vector<std::string>& names = router_.nodes();
  const auto node = static_cast<std::size_t>(std::find(names.begin(), names.end(), source) - names.begin());
  if (node >= names.size()) return;
  if (node > 0) {
    sim::VehicleSimState& v = state_.vehicles[node - 1];
    if (!v.alive) return;
    v.result.comm_bytes_sent += bytes;
    ++v.result.messages_sent;
  }
  state_.comm_bytes += bytes;
}

std::vector<bool> CaricBridge::AliveNodes() const {
  std::vector<bool> alive{true};
  for (const sim::VehicleSimState& v : state_.vehicles) alive.push_back(v.alive);
  return alive;
}

sim::MissionResult CaricBridge::Result(double wall_time_s) {
  std::vector<float> no_planner_ticks;
  sim::MissionResult r = recorder_.Result(*model_, state_, no_planner_ticks, wall_time_s);
  r.warnings.insert(r.warnings.end(), warnings_.begin(), warnings_.end());
  for (std::size_t i = 0; i < counters_.size(); ++i) {
    const CommandCounters& c = counters_[i];
    const std::string who = "vehicle '" + model_->roster[i + 1].name + "': ";
    if (c.rejected > 0 && warned_[i] > kWarningsPerVehicle) {
      r.warnings.push_back(who + std::to_string(c.rejected) + " malformed commands dropped in all");
    }
    if (c.flood_ticks > 0) {
      r.warnings.push_back(who + "flooded its commands before " + std::to_string(c.flood_ticks) + " ticks; " +
                           std::to_string(c.superseded) + " commands superseded unflown in all");
    }
  }
  return r;
}

}  // namespace si::bridge
