#pragma once
// The planners of a mission: one per roster node, each ticked at its own period on an observation made
// from the state (its own body and gimbal, the time, what its mailbox holds), never on anything else.
// The planners due at a tick run in parallel (TBB, in the caller's arena); what they decide is
// gathered per node, so the result does not depend on the number of threads.

#include <memory>
#include <vector>

#include "core/error.h"
#include "sim/clock.h"
#include "sim/planner.h"
#include "sim/step.h"

namespace si::sim {

struct Model;
struct State;

class PlannerHost {
 public:
  // One planner per roster node from the factory; an error names the node.
  static Expected<std::unique_ptr<PlannerHost>> Make(const Model& model, const PlannerFactory& make_planner);

  // Ticks the planners due at state.tick (taking their mailboxes) and returns what they decided. A
  // vehicle that is dead or whose planner threw is never ticked again; nor is a GCS planner that threw.
  Inputs Decide(State& state);

  // CPU time of every planner tick so far, in milliseconds (of the thread that ran it).
  std::vector<float>& tick_ms() { return tick_ms_; }

 private:
  struct Node {
    std::unique_ptr<Planner> planner;
    Tick period_ticks = 40;
    Tick next_tick = 0;
  };

  explicit PlannerHost(const Model& model) : model_(model) {}
  [[nodiscard]] Observation Observe(State& state, std::size_t node) const;

  const Model& model_;
  std::vector<Node> nodes_;
  std::vector<std::size_t> due_;           // scratch: the nodes ticked at this tick
  std::vector<Observation> observations_;  // scratch, one per due node
  std::vector<float> due_ms_;              // scratch, one per due node
  std::vector<float> tick_ms_;
};

}  // namespace si::sim
