#include "sim/mission.h"

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "sim/model.h"
#include "sim/state.h"
#include "sim/step.h"

namespace si::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point from) { return std::chrono::duration<double>(Clock::now() - from).count(); }

// CPU time of the calling thread: a planner tick's cost without the time the thread was preempted
// (on a loaded machine, wall time would measure the other processes).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct PlannerNode {
  std::unique_ptr<Planner> planner;
  Tick period_ticks = 40;
  Tick next_tick = 0;
};

class PlannerHost {
 public:
  explicit PlannerHost(const Model& model) : model_(model) {}

  Status Make(const PlannerFactory& make_planner) {
    for (const auto& entry : model_.roster) {
      auto planner = make_planner(entry);
      if (!planner) return Error{"planner for '" + entry.name + "': " + planner.error().message};
      PlannerNode node;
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

  // Ticks the planners due at state.tick on their observations (taking their mailboxes) and returns
  // what they decided. A vehicle that is dead or whose planner failed is never ticked again.
  Inputs Decide(State& state) {
    Inputs inputs;
    const auto section = Clock::now();
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      PlannerNode& node = nodes_[n];
      if (state.tick < node.next_tick) continue;
      node.next_tick += node.period_ticks;
      const VehicleSimState* vehicle = n == 0 ? nullptr : &state.vehicles[n - 1];
      if (vehicle != nullptr && (!vehicle->alive || !vehicle->result.planner_error.empty())) continue;
      if (inputs.nodes.empty()) inputs.nodes.resize(nodes_.size());

      const Observation obs = Observe(state, n);
      NodeInput& input = inputs.nodes[n];
      const double tick_start = ThreadCpuSeconds();
      try {
        PlannerOutput out = node.planner->Tick(obs);
        tick_ms_.push_back(static_cast<float>(1e3 * (ThreadCpuSeconds() - tick_start)));
        input.setpoint = out.setpoint;
        input.gimbal = out.gimbal;
        input.outbox = std::move(out.outbox);
      } catch (const std::exception& e) {
        Stop(node, input, e.what());
      } catch (...) {
        Stop(node, input, "unknown exception");
      }
    }
    state.profile.planner_s += Seconds(section);
    return inputs;
  }

  std::vector<float>& tick_ms() { return tick_ms_; }

 private:
  Observation Observe(State& state, std::size_t n) const {
    Observation obs;
    obs.time_s = TicksToSeconds(state.tick);
    obs.mission_time_s = state.started() ? TicksToSeconds(state.tick - state.start_tick) : 0.0;
    obs.time_limit_s = model_.time_limit_s;
    obs.name = model_.roster[n].name;
    obs.role = model_.roster[n].role;
    obs.boxes = &model_.scenario->boxes();
    obs.roster = &model_.roster;
    if (n > 0) {
      obs.state = state.vehicles[n - 1].body;
      obs.gimbal = state.vehicles[n - 1].gimbal;
    } else {
      obs.state.position_m = model_.scenario->gcs_position_m();
    }
    NodeMailbox& mailbox = state.mailboxes[n];
    obs.scans = std::move(mailbox.scans);
    obs.depth_images = std::move(mailbox.depth_images);
    obs.inbox = std::move(mailbox.inbox);
    mailbox.scans.clear();
    mailbox.depth_images.clear();
    mailbox.inbox.clear();
    return obs;
  }

  static void Stop(PlannerNode& node, NodeInput& input, const std::string& what) {
    input = NodeInput{};
    input.failure = what;
    node.next_tick = std::numeric_limits<sim::Tick>::max();
  }

  const Model& model_;
  std::vector<PlannerNode> nodes_;
  std::vector<float> tick_ms_;
};

}  // namespace

Expected<MissionResult> RunMission(const Model& model, const PlannerFactory& make_planner,
                                   const ProgressCallback& progress, ReplayWriter* replay) {
  PlannerHost planners(model);
  if (auto s = planners.Make(make_planner); !s) return s.error();
  const auto wall_start = Clock::now();
  State state = MakeInitialState(model);
  Recorder recorder(model, progress, replay);
  const int threads = model.config.threads > 0 ? model.config.threads : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (;;) {
      Step(model, state, planners.Decide(state));
      recorder.AfterStep(model, state);
      if (state.started() && state.tick - 1 - state.start_tick >= model.limit_ticks) break;
    }
  });
  return recorder.Result(model, state, planners.tick_ms(), Seconds(wall_start));
}

Expected<MissionResult> RunMission(const Scenario& scenario, const MissionConfig& config,
                                   const PlannerFactory& make_planner, const ProgressCallback& progress,
                                   ReplayWriter* replay) {
  auto model = MakeModel(scenario, config);
  if (!model) return model.error();
  return RunMission(**model, make_planner, progress, replay);
}

}  // namespace si::sim
