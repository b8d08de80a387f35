#include "sim/mission.h"

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <optional>

#include "sim/clock.h"
#include "sim/comms.h"
#include "sim/replay.h"
#include "sim/scoring.h"
#include "world/ray_caster.h"

namespace si::sim {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kAirborneHeight_m = 0.1;
constexpr double kTakeoffSpeed_mps = 0.1;
constexpr std::size_t kReplayLidarPointsPerScan = 64;
// The GCS body: a 0.1 x 0.1 x 0.16 m box, as the smallest vertical cylinder around it.
constexpr double kGcsRadius_m = 0.0707;
constexpr double kGcsHalfHeight_m = 0.08;

double Seconds(Clock::time_point from) { return std::chrono::duration<double>(Clock::now() - from).count(); }

// CPU time of the calling thread: a planner tick's cost without the time the thread was preempted
// (on a loaded machine, wall time would measure the other processes).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct VehicleSlot {
  VehicleSpawn spawn;
  VehicleModel model;
  VehicleDynamics dynamics;
  Gimbal gimbal;
  VehicleState state;
  ControllerState controller;
  GimbalState gimbal_state;
  std::optional<Setpoint> setpoint;
  Tick setpoint_tick = 0;
  std::optional<GimbalCommand> gimbal_command;
  Tick gimbal_command_tick = 0;
  bool alive = true;
  VehicleResult result;
  LidarScan scan;                    // scratch for the current lidar tick
  DepthImage depth;                  // scratch for the current depth-camera tick
  std::vector<PointScore> captured;  // scratch for the current capture tick
  std::size_t capture_rays = 0;

  VehicleSlot(const VehicleSpawn& s, const Scenario& scenario)
      : spawn(s), model(scenario.model(s.role)), dynamics(model), gimbal(scenario.spec().gimbal) {
    state.position_m = s.position_m;
    state.yaw_rad = s.yaw_rad;
    result.name = s.name;
    result.role = RoleName(s.role);
  }

  [[nodiscard]] VerticalCylinder Body() const {
    return VerticalCylinder{state.position_m, model.body_radius_m, model.body_half_height_m};
  }
  [[nodiscard]] bool Airborne() const { return state.position_m.z() > kAirborneHeight_m + 1e-6; }
};

struct NodeSlot {
  RosterEntry entry;
  std::unique_ptr<Planner> planner;
  Tick period_ticks = 40;
  Tick next_tick = 0;
  std::vector<Message> inbox;
  std::vector<LidarScan> scans;
  std::vector<DepthImage> depth_images;
};

bool Finite(const Setpoint& s) {
  return s.position_m.allFinite() && s.velocity_mps.allFinite() && s.acceleration_mps2.allFinite() &&
         std::isfinite(s.yaw_rad);
}

bool Finite(const GimbalCommand& g) { return std::isfinite(g.pitch) && std::isfinite(g.yaw); }

class MissionRun {
 public:
  MissionRun(const Scenario& scenario, const MissionConfig& config, std::vector<VehicleSpawn> fleet)
      : scenario_(scenario),
        config_(config),
        caster_(scenario.mesh()),
        scorer_(scenario, caster_),
        board_(fleet.size(), scenario.interest_points().size()) {
    for (const auto& spawn : fleet) vehicles_.emplace_back(spawn, scenario);
    roster_.push_back({"gcs", NodeRole::kGcs});
    for (const auto& v : vehicles_) {
      roster_.push_back(
          {v.spawn.name, v.spawn.role == Role::kExplorer ? NodeRole::kExplorer : NodeRole::kPhotographer});
    }
    time_limit_s_ = config.time_limit_s > 0 ? config.time_limit_s : scenario.time_limit_s();
    depth_period_ticks_ = std::max<Tick>(1, SecondsToTicks(1.0 / config.depth_camera.rate_hz));
    last_frame_record_.assign(scenario.interest_points().size(), 0.0);
  }

  Status CheckSpawns() const {
    for (const auto& v : vehicles_) {
      if (caster_.Overlaps(v.Body())) {
        return Error{"vehicle '" + v.spawn.name + "' spawns inside the structure at (" +
                     std::to_string(v.spawn.position_m.x()) + ", " + std::to_string(v.spawn.position_m.y()) + ", " +
                     std::to_string(v.spawn.position_m.z()) + ")"};
      }
    }
    return Ok{};
  }

  Status MakePlanners(const PlannerFactory& make_planner) {
    for (const auto& entry : roster_) {
      auto planner = make_planner(entry);
      if (!planner) return Error{"planner for '" + entry.name + "': " + planner.error().message};
      NodeSlot node;
      node.entry = entry;
      node.planner = std::move(*planner);
      const double period = node.planner->TickPeriod_s();
      if (!(period > 0.0) || !std::isfinite(period)) {
        return Error{"planner for '" + entry.name + "': tick period must be > 0 s"};
      }
      node.period_ticks = std::max<Tick>(1, SecondsToTicks(period));
      nodes_.push_back(std::move(node));
    }
    return Ok{};
  }

  MissionResult Run(const ProgressCallback& progress, ReplayWriter* replay) {
    const auto wall_start = Clock::now();
    const int threads = config_.threads > 0 ? config_.threads : tbb::info::default_concurrency();
    tbb::task_arena arena(threads);
    arena.execute([&] { Loop(progress, replay); });
    return Finish(Seconds(wall_start));
  }

 private:
  void Loop(const ProgressCallback& progress, ReplayWriter* replay) {
    const Tick limit_ticks = SecondsToTicks(time_limit_s_);
    const Tick max_wait_ticks = SecondsToTicks(config_.max_wait_for_takeoff_s);
    for (tick_ = 0;; ++tick_) {
      const auto section = Clock::now();
      if (tick_ % kTopologyPeriodTicks == 0) UpdateTopology();
      profile_.topology_s += Seconds(section);

      TickPlanners();
      StepVehicles();
      if (tick_ % kLidarPeriodTicks == 0) ScanLidars();
      if (config_.depth_camera.enabled && tick_ % depth_period_ticks_ == 0) RenderDepthImages();
      if (started() && tick_ % kCapturePeriodTicks == 0) Capture();
      if (started() && tick_ % kCapturePeriodTicks == 0) TrackBoxes();
      if (started() && !config_.faults.empty()) ApplyFaults();

      if (!started() && (AnyTakeoff() || tick_ >= max_wait_ticks)) start_tick_ = tick_;
      if (started()) {
        const Tick mission_ticks = tick_ - start_tick_;
        if (mission_ticks % kTimelinePeriodTicks == 0) {
          timeline_.emplace_back(TicksToSeconds(mission_ticks), board_.GcsScore());
          if (progress) progress(TicksToSeconds(mission_ticks), time_limit_s_, board_.GcsScore());
        }
        if (replay != nullptr && mission_ticks % kReplayPeriodTicks == 0) WriteFrame(*replay, mission_ticks);
        if (mission_ticks >= limit_ticks) break;
      }
    }
  }

  [[nodiscard]] bool started() const { return start_tick_ >= 0; }

  bool AnyTakeoff() const {
    for (const auto& v : vehicles_) {
      if (v.alive && v.state.position_m.z() > kAirborneHeight_m && v.state.velocity_mps.norm() > kTakeoffSpeed_mps) {
        return true;
      }
    }
    return false;
  }

  void TrackBoxes() {
    const auto& boxes = scenario_.boxes();
    for (auto& v : vehicles_) {
      if (!v.alive) continue;
      for (std::size_t b = 0; b < boxes.size(); ++b) {
        if (!boxes[b].Contains(v.state.position_m)) continue;
        auto& entered = v.result.boxes_entered;
        const int index = static_cast<int>(b);
        if (std::find(entered.begin(), entered.end(), index) == entered.end()) {
          entered.insert(std::upper_bound(entered.begin(), entered.end(), index), index);
        }
      }
    }
  }

  // Kills take effect at their tick; link cuts and lidar outages are applied where links and scans
  // are made, and reported here when they begin and end.
  void ApplyFaults() {
    const Tick now = tick_ - start_tick_;
    const auto at = [&](double t_s) { return std::isfinite(t_s) && SecondsToTicks(t_s) == now; };
    for (const VehicleKill& k : config_.faults.kills) {
      if (!at(k.time_s)) continue;
      for (auto& v : vehicles_) {
        if (v.spawn.name != k.vehicle || !v.alive) continue;
        v.alive = false;
        v.result.killed_by_fault = true;
        fault_events_.push_back(FaultEvent{MissionTime(), "kill " + k.vehicle});
      }
    }
    for (const LinkCut& c : config_.faults.link_cuts) {
      const std::string what = c.b.empty() ? "links of " + c.a : "link " + c.a + " - " + c.b;
      if (at(c.from_s)) fault_events_.push_back(FaultEvent{MissionTime(), what + " cut"});
      if (at(c.to_s)) fault_events_.push_back(FaultEvent{MissionTime(), what + " restored"});
    }
    for (const LidarOutage& o : config_.faults.lidar_outages) {
      if (at(o.from_s)) fault_events_.push_back(FaultEvent{MissionTime(), "lidar of " + o.vehicle + " stopped"});
      if (at(o.to_s)) fault_events_.push_back(FaultEvent{MissionTime(), "lidar of " + o.vehicle + " back"});
    }
  }

  void UpdateTopology() {
    comm_nodes_.clear();
    comm_nodes_.push_back(CommNode{scenario_.gcs_position_m(), 0.1, true,
                                   VerticalCylinder{scenario_.gcs_position_m(), kGcsRadius_m, kGcsHalfHeight_m}});
    for (const auto& v : vehicles_) {
      comm_nodes_.push_back(CommNode{v.state.position_m, v.model.antenna_offset_m, v.alive, v.Body()});
    }
    topology_.Update(caster_, comm_nodes_, config_.comm_mode == CommMode::kUnlimited);
    profile_.topology_rays += topology_.last_ray_count();
    if (!started()) return;
    if (!config_.faults.link_cuts.empty()) {
      const double t = MissionTime();
      for (std::size_t a = 0; a < roster_.size(); ++a) {
        for (std::size_t b = a + 1; b < roster_.size(); ++b) {
          if (LinkCutAt(config_.faults, roster_[a].name, roster_[b].name, t)) topology_.Cut(a, b);
        }
      }
    }
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      if (vehicles_[i].alive && topology_.Linked(0, i + 1)) board_.Upload(i);
    }
  }

  void TickPlanners() {
    const auto section = Clock::now();
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      NodeSlot& node = nodes_[n];
      if (tick_ < node.next_tick) continue;
      node.next_tick += node.period_ticks;
      VehicleSlot* vehicle = n == 0 ? nullptr : &vehicles_[n - 1];
      if (vehicle != nullptr && (!vehicle->alive || !vehicle->result.planner_error.empty())) continue;

      Observation obs;
      obs.time_s = TicksToSeconds(tick_);
      obs.mission_time_s = started() ? TicksToSeconds(tick_ - start_tick_) : 0.0;
      obs.time_limit_s = time_limit_s_;
      obs.name = node.entry.name;
      obs.role = node.entry.role;
      obs.boxes = &scenario_.boxes();
      obs.roster = &roster_;
      if (vehicle != nullptr) {
        obs.state = vehicle->state;
        obs.gimbal = vehicle->gimbal_state;
      } else {
        obs.state.position_m = scenario_.gcs_position_m();
      }
      obs.scans = std::move(node.scans);
      obs.depth_images = std::move(node.depth_images);
      obs.inbox = std::move(node.inbox);
      node.scans.clear();
      node.depth_images.clear();
      node.inbox.clear();

      PlannerOutput out;
      const double tick_start = ThreadCpuSeconds();
      try {
        out = node.planner->Tick(obs);
        tick_ms_.push_back(static_cast<float>(1e3 * (ThreadCpuSeconds() - tick_start)));
      } catch (const std::exception& e) {
        Fail(n, vehicle, e.what());
        continue;
      } catch (...) {
        Fail(n, vehicle, "unknown exception");
        continue;
      }
      if (vehicle != nullptr) Apply(*vehicle, out);
      Route(n, std::move(out.outbox));
    }
    profile_.planner_s += Seconds(section);
  }

  void Fail(std::size_t node, VehicleSlot* vehicle, const std::string& what) {
    const std::string message = "planner of '" + nodes_[node].entry.name +
                                "' threw at t = " + std::to_string(TicksToSeconds(tick_)) + " s: " + what;
    warnings_.push_back(message);
    if (vehicle != nullptr) {
      vehicle->result.planner_error = what;
      vehicle->setpoint.reset();  // hold from now on
      vehicle->gimbal_command.reset();
    } else {
      nodes_[node].next_tick = std::numeric_limits<Tick>::max();
    }
  }

  void Apply(VehicleSlot& v, const PlannerOutput& out) {
    if (out.setpoint) {
      if (Finite(*out.setpoint)) {
        v.setpoint = out.setpoint;
        v.setpoint_tick = tick_;
      } else {
        ++v.result.rejected_setpoints;
      }
    }
    if (out.gimbal) {
      if (Finite(*out.gimbal)) {
        v.gimbal_command = out.gimbal;
        v.gimbal_command_tick = tick_;
      } else {
        ++v.result.rejected_setpoints;
      }
    }
  }

  void Route(std::size_t from, std::vector<Message> outbox) {
    for (auto& message : outbox) {
      message.from = nodes_[from].entry.name;
      const std::size_t bytes = EncodedSize(message);
      comm_bytes_ += bytes;
      if (from > 0) {
        vehicles_[from - 1].result.comm_bytes_sent += bytes;
        ++vehicles_[from - 1].result.messages_sent;
      }
      for (std::size_t to = 0; to < nodes_.size(); ++to) {
        if (to == from) continue;
        if (message.to != kBroadcast && message.to != nodes_[to].entry.name) continue;
        if (to > 0 && !vehicles_[to - 1].alive) continue;
        if (!topology_.Linked(from, to)) continue;
        nodes_[to].inbox.push_back(message);
      }
    }
  }

  void StepVehicles() {
    const auto section = Clock::now();
    const bool control = tick_ % kControllerPeriodTicks == 0;
    const bool gimbal = tick_ % kGimbalPeriodTicks == 0;
    for (auto& v : vehicles_) {
      if (v.alive && control) {
        const bool fresh = v.setpoint && tick_ - v.setpoint_tick <= kCommandTimeoutTicks;
        v.dynamics.Control(fresh ? &*v.setpoint : nullptr, v.state, v.controller);
      }
      if (v.alive && gimbal) {
        const bool fresh = v.gimbal_command && tick_ - v.gimbal_command_tick <= kCommandTimeoutTicks;
        v.gimbal.Update(fresh ? &*v.gimbal_command : nullptr, v.gimbal_state);
      }
      const Vec3 before = v.state.position_m;
      v.dynamics.Step(kPhysicsStep_s, v.alive, v.controller, v.state);
      if (v.alive) {
        v.gimbal.Step(kPhysicsStep_s, v.gimbal_state);
        v.result.distance_m += (v.state.position_m - before).norm();
      }
    }
    profile_.rest_s += Seconds(section);
    const auto collisions = Clock::now();
    DetectCollisions();
    profile_.collision_s += Seconds(collisions);
  }

  void Kill(VehicleSlot& v, const std::string& other) {
    v.alive = false;
    collisions_.push_back(CollisionEvent{MissionTime(), v.spawn.name, other, v.state.position_m});
  }

  double MissionTime() const { return started() ? TicksToSeconds(tick_ - start_tick_) : 0.0; }

  void DetectCollisions() {
    const VerticalCylinder gcs{scenario_.gcs_position_m(), kGcsRadius_m, kGcsHalfHeight_m};
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      VehicleSlot& v = vehicles_[i];
      if (!v.alive || !v.Airborne()) continue;
      if (caster_.Overlaps(v.Body())) {
        Kill(v, "structure");
        continue;
      }
      if (CylindersTouch(v.Body(), gcs)) {
        Kill(v, "gcs");
        continue;
      }
      for (std::size_t j = i + 1; j < vehicles_.size(); ++j) {
        VehicleSlot& w = vehicles_[j];
        if (w.alive && CylindersTouch(v.Body(), w.Body())) {
          Kill(v, w.spawn.name);
          Kill(w, v.spawn.name);
          break;
        }
      }
    }
  }

  static bool CylindersTouch(const VerticalCylinder& a, const VerticalCylinder& b) {
    const double dz = std::abs(a.center_m.z() - b.center_m.z());
    const double dxy = (a.center_m.head<2>() - b.center_m.head<2>()).norm();
    return dz <= a.half_height_m + b.half_height_m && dxy <= a.radius_m + b.radius_m;
  }

  void ScanLidars() {
    const auto section = Clock::now();
    const double t = TicksToSeconds(tick_);
    lidar_slots_.clear();
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      if (!vehicles_[i].alive || !vehicles_[i].model.has_lidar) continue;
      if (started() && !config_.faults.lidar_outages.empty() &&
          LidarStoppedAt(config_.faults, vehicles_[i].spawn.name, MissionTime()))
        continue;
      lidar_slots_.push_back(i);
    }
    tbb::parallel_for(std::size_t{0}, lidar_slots_.size(), [&](std::size_t k) {
      VehicleSlot& v = vehicles_[lidar_slots_[k]];
      lidar_.Scan(caster_, v.state.R_world_body(), v.state.position_m, t, v.scan);
    });
    for (std::size_t i : lidar_slots_) {
      profile_.lidar_rays += static_cast<std::size_t>(lidar_.RaysPerScan());
      AddReplayLidar(vehicles_[i].scan);
      nodes_[i + 1].scans.push_back(vehicles_[i].scan);
    }
    profile_.lidar_s += Seconds(section);
  }

  void RenderDepthImages() {
    const auto section = Clock::now();
    const double t = TicksToSeconds(tick_);
    tbb::parallel_for(std::size_t{0}, vehicles_.size(), [&](std::size_t i) {
      VehicleSlot& v = vehicles_[i];
      if (!v.alive) return;
      const CameraPose pose = ComputeCameraPose(v.state, v.gimbal_state, scenario_.spec().camera);
      RenderDepth(caster_, config_.depth_camera, pose.position_W_m, pose.R_world_cam, t, v.depth);
    });
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      if (!vehicles_[i].alive) continue;
      profile_.depth_rays += vehicles_[i].depth.depth_m.size();
      nodes_[i + 1].depth_images.push_back(vehicles_[i].depth);
    }
    profile_.depth_s += Seconds(section);
  }

  void AddReplayLidar(const LidarScan& scan) {
    if (scan.points_W_m.empty()) return;
    const std::size_t stride = std::max<std::size_t>(1, scan.points_W_m.size() / kReplayLidarPointsPerScan);
    for (std::size_t i = 0; i < scan.points_W_m.size(); i += stride) {
      replay_lidar_.push_back(scan.points_W_m[i].cast<float>());
    }
  }

  void Capture() {
    const auto section = Clock::now();
    tbb::parallel_for(std::size_t{0}, vehicles_.size(), [&](std::size_t i) {
      VehicleSlot& v = vehicles_[i];
      v.captured.clear();
      v.capture_rays = 0;
      if (!v.alive) return;
      v.capture_rays = scorer_.Score(ComputeCameraPose(v.state, v.gimbal_state, scenario_.spec().camera), v.captured);
    });
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      board_.RecordCapture(i, vehicles_[i].captured);
      profile_.capture_rays += vehicles_[i].capture_rays;
    }
    profile_.capture_s += Seconds(section);
  }

  void WriteFrame(ReplayWriter& replay, Tick mission_ticks) {
    ReplayFrame frame;
    frame.time_s = TicksToSeconds(mission_ticks);
    frame.score = board_.GcsScore();
    for (const auto& v : vehicles_) {
      frame.vehicles.push_back(ReplayVehicle{v.state.position_m, v.state.yaw_rad, v.state.roll_rad, v.state.pitch_rad,
                                             v.gimbal_state.pitch_rad, v.gimbal_state.yaw_rad, v.alive});
    }
    const auto& record = board_.GcsRecord();
    for (std::size_t p = 0; p < record.size(); ++p) {
      if (record[p] != last_frame_record_[p]) {
        frame.detections.push_back(ReplayDetection{static_cast<std::uint32_t>(p), static_cast<float>(record[p])});
        last_frame_record_[p] = record[p];
      }
    }
    frame.links = topology_.Pairs();
    frame.lidar_points = std::move(replay_lidar_);
    replay_lidar_.clear();
    replay.Write(frame);
  }

  MissionResult Finish(double wall_time_s) {
    MissionResult r;
    r.scenario = scenario_.name();
    r.strategy = config_.strategy;
    r.fleet = FleetName(
        FleetSize{static_cast<int>(std::count_if(vehicles_.begin(), vehicles_.end(),
                                                 [](const auto& v) { return v.spawn.role == Role::kExplorer; })),
                  static_cast<int>(std::count_if(vehicles_.begin(), vehicles_.end(),
                                                 [](const auto& v) { return v.spawn.role == Role::kPhotographer; }))});
    r.seed = config_.seed;
    r.comm_mode = CommModeName(config_.comm_mode);
    r.time_limit_s = time_limit_s_;
    r.mission_start_s = TicksToSeconds(start_tick_);
    r.score = board_.GcsScore();
    r.max_score = static_cast<double>(scenario_.interest_points().size());
    r.points_detected = board_.GcsPointsDetected();
    r.collisions = collisions_;
    r.faults = fault_events_;
    r.comm_bytes = comm_bytes_;
    r.timeline = timeline_;
    r.warnings = warnings_;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      VehicleResult vr = vehicles_[i].result;
      vr.alive = vehicles_[i].alive;
      vr.final_position_m = vehicles_[i].state.position_m;
      vr.ended_home = vr.alive && (vr.final_position_m - vehicles_[i].spawn.position_m).head<2>().norm() < 2.0;
      for (double s : board_.VehicleRecord(i)) vr.best_record_sum += s;
      r.vehicles_alive += vr.alive ? 1 : 0;
      if (vr.rejected_setpoints > 0) {
        r.warnings.push_back("vehicle '" + vr.name + "': " + std::to_string(vr.rejected_setpoints) +
                             " non-finite commands rejected");
      }
      r.vehicles.push_back(vr);
    }
    r.wall_time_s = wall_time_s;
    r.real_time_factor = wall_time_s > 0 ? time_limit_s_ / wall_time_s : 0.0;
    r.profile = profile_;
    r.profile.planner_ticks = tick_ms_.size();
    if (!tick_ms_.empty()) {
      const auto quantile = [&](double q) {
        const auto k = static_cast<std::size_t>(q * static_cast<double>(tick_ms_.size() - 1));
        std::nth_element(tick_ms_.begin(), tick_ms_.begin() + static_cast<std::ptrdiff_t>(k), tick_ms_.end());
        return static_cast<double>(tick_ms_[k]);
      };
      r.profile.planner_tick_median_ms = quantile(0.5);
      r.profile.planner_tick_p99_ms = quantile(0.99);
      r.profile.planner_tick_max_ms = static_cast<double>(*std::max_element(tick_ms_.begin(), tick_ms_.end()));
    }
    return r;
  }

  const Scenario& scenario_;
  MissionConfig config_;
  RayCaster caster_;
  CaptureScorer scorer_;
  ScoreBoard board_;
  Lidar lidar_;
  Topology topology_;
  std::vector<VehicleSlot> vehicles_;
  std::vector<NodeSlot> nodes_;
  std::vector<RosterEntry> roster_;
  std::vector<CommNode> comm_nodes_;
  std::vector<std::size_t> lidar_slots_;
  std::vector<Vec3f> replay_lidar_;
  std::vector<double> last_frame_record_;
  std::vector<CollisionEvent> collisions_;
  std::vector<FaultEvent> fault_events_;
  std::vector<float> tick_ms_;
  std::vector<std::pair<double, double>> timeline_;
  std::vector<std::string> warnings_;
  std::size_t comm_bytes_ = 0;
  double time_limit_s_ = 0.0;
  Tick tick_ = 0;
  Tick start_tick_ = -1;
  Tick depth_period_ticks_ = 40;
  TimeProfile profile_;
};

}  // namespace

const char* CommModeName(CommMode mode) { return mode == CommMode::kUnlimited ? "unlimited" : "line-of-sight"; }

Expected<MissionResult> RunMission(const Scenario& scenario, const MissionConfig& config,
                                   const PlannerFactory& make_planner, const ProgressCallback& progress,
                                   ReplayWriter* replay) {
  const FleetSize fleet = config.fleet.explorers + config.fleet.photographers > 0 ? config.fleet : FleetOf(scenario);
  if (!(config.time_limit_s >= 0.0) || !std::isfinite(config.time_limit_s)) {
    return Error{"time limit must be a finite number of seconds >= 0"};
  }
  if (config.depth_camera.enabled && !ValidDepthCamera(config.depth_camera)) {
    return Error{"depth camera: sizes must be 1..4096 px, FOVs in (0, 180) deg, range and rate > 0"};
  }
  MissionRun run(scenario, config, SelectFleet(scenario, fleet));
  if (!config.faults.empty()) {
    std::vector<std::string> nodes{"gcs"};
    for (const auto& v : SelectFleet(scenario, fleet)) nodes.push_back(v.name);
    if (auto s = ValidateFaults(config.faults, nodes); !s) return Error{"faults: " + s.error().message};
  }
  if (auto s = run.CheckSpawns(); !s) return s.error();
  if (auto s = run.MakePlanners(make_planner); !s) return s.error();
  return run.Run(progress, replay);
}

}  // namespace si::sim
