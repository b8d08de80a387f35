#include "sim/mission.h"

#include <tbb/info.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <chrono>

#include "sim/model.h"
#include "sim/planner_host.h"
#include "sim/state.h"
#include "sim/step.h"

namespace si::sim {

Expected<MissionResult> RunMission(const Model& model, const PlannerFactory& make_planner,
                                   const ProgressCallback& progress, ReplayWriter* replay) {
  auto planners = PlannerHost::Make(model, make_planner);
  if (!planners) return planners.error();
  const auto wall_start = std::chrono::steady_clock::now();
  State state = MakeInitialState(model);
  Recorder recorder(model, progress, replay);
  const int threads = model.config.threads > 0 ? model.config.threads : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (;;) {
      // The first part of a tick reads only the state before it: it runs while the planners decide.
      Inputs inputs;
      if (TickNeedsPreparation(state)) {
        tbb::parallel_invoke([&] { inputs = (*planners)->Decide(state); }, [&] { PrepareTick(model, state); });
      } else {
        inputs = (*planners)->Decide(state);
      }
      Step(model, state, std::move(inputs));
      recorder.AfterStep(model, state);
      if (state.started() && state.tick - 1 - state.start_tick >= model.limit_ticks) break;
    }
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return recorder.Result(model, state, (*planners)->tick_ms(), wall_s);
}

Expected<MissionResult> RunMission(const Scenario& scenario, const MissionConfig& config,
                                   const PlannerFactory& make_planner, const ProgressCallback& progress,
                                   ReplayWriter* replay) {
  auto model = MakeModel(scenario, config);
  if (!model) return model.error();
  return RunMission(**model, make_planner, progress, replay);
}

}  // namespace si::sim
