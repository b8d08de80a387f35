#include "sim/planner_host.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "sim/model.h"
#include "sim/state.h"

namespace si::sim {
namespace {

// CPU time of the calling thread: a planner tick's cost without the time the thread was preempted
// (on a loaded machine, wall time would measure the other processes).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

Expected<std::unique_ptr<PlannerHost>> PlannerHost::Make(const Model& model, const PlannerFactory& make_planner) {
  std::unique_ptr<PlannerHost> host(new PlannerHost(model));
  for (const auto& entry : model.roster) {
    auto planner = make_planner(entry);
    if (!planner) return Error{"planner for '" + entry.name + "': " + planner.error().message};
    if (*planner == nullptr) return Error{"planner for '" + entry.name + "': the factory made none"};
    Node node;
    node.planner = std::move(*planner);
    const double period = node.planner->TickPeriod_s();
    if (!(period > 0.0) || !std::isfinite(period)) {
      return Error{"planner for '" + entry.name + "': tick period must be > 0 s"};
    }
    node.period_ticks = std::max<Tick>(1, SecondsToTicks(period));
    host->nodes_.push_back(std::move(node));
  }
  return host;
}

Inputs PlannerHost::Decide(State& state) {
  due_.clear();
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    Node& node = nodes_[n];
    if (node.next_tick == std::numeric_limits<Tick>::max()) {
      // Stopped for good (its planner threw): nobody will read what still reaches it.
      state.mailboxes[n] = NodeMailbox{};
      continue;
    }
    if (state.tick < node.next_tick) continue;
    node.next_tick += node.period_ticks;
    const VehicleSimState* vehicle = n == 0 ? nullptr : &state.vehicles[n - 1];
    if (vehicle != nullptr && (!vehicle->alive || !vehicle->result.planner_error.empty())) {
      node.next_tick = std::numeric_limits<Tick>::max();  // never ticked again
      state.mailboxes[n] = NodeMailbox{};
      continue;
    }
    due_.push_back(n);
  }
  Inputs inputs;
  if (due_.empty()) return inputs;

  const auto wall_start = std::chrono::steady_clock::now();
  inputs.nodes.resize(nodes_.size());
  observations_.resize(due_.size());
  due_ms_.assign(due_.size(), -1.0f);
  for (std::size_t k = 0; k < due_.size(); ++k) observations_[k] = Observe(state, due_[k]);
  tbb::parallel_for(std::size_t{0}, due_.size(), [&](std::size_t k) {
    const std::size_t n = due_[k];
    NodeInput& input = inputs.nodes[n];
    const double tick_start = ThreadCpuSeconds();
    try {
      PlannerOutput out = nodes_[n].planner->Tick(observations_[k]);
      due_ms_[k] = static_cast<float>(1e3 * (ThreadCpuSeconds() - tick_start));
      input.setpoint = out.setpoint;
      input.gimbal = out.gimbal;
      input.outbox = std::move(out.outbox);
      input.status = std::move(out.status);
    } catch (const std::exception& e) {
      input.failure = e.what();
    } catch (...) {
      input.failure = "unknown exception";
    }
  });
  for (std::size_t k = 0; k < due_.size(); ++k) {
    if (due_ms_[k] >= 0.0f) tick_ms_.push_back(due_ms_[k]);
    if (inputs.nodes[due_[k]].failure) nodes_[due_[k]].next_tick = std::numeric_limits<Tick>::max();
  }
  state.profile.planner_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return inputs;
}

Observation PlannerHost::Observe(State& state, std::size_t n) const {
  Observation obs;
  obs.time_s = TicksToSeconds(state.tick);
  obs.mission_time_s = state.started() ? TicksToSeconds(state.tick - state.start_tick) : 0.0;
  obs.time_limit_s = model_.time_limit_s;
  obs.name = model_.roster[n].name;
  obs.role = model_.roster[n].role;
  obs.boxes = &model_.scenario->boxes();
  obs.roster = &model_.roster;
  obs.r_des_mm_per_px = model_.scenario->r_des_mm_per_px();
  obs.seed = NodeSeed(model_.config.seed, n);
  if (n > 0) {
    obs.alive = state.vehicles[n - 1].alive;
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

}  // namespace si::sim
