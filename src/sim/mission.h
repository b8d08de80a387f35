#pragma once
// Runs one mission: a loop over the planners, sim::Step and the recorder until the time limit. The
// simulator owns all true state (sim/state.h); planners get observations only (sim/planner.h).

#include "core/error.h"
#include "scenario/scenario.h"
#include "sim/mission_config.h"
#include "sim/planner.h"  // PlannerFactory
#include "sim/recorder.h"
#include "sim/result.h"

namespace si::sim {

struct Model;
class ReplayWriter;

// Bad configurations (a spawn inside the structure, a planner that cannot be made) are Errors; what
// happens during the mission (collisions, planner exceptions) is in the result.
Expected<MissionResult> RunMission(const Scenario& scenario, const MissionConfig& config,
                                   const PlannerFactory& make_planner, const ProgressCallback& progress = {},
                                   ReplayWriter* replay = nullptr);

// The same on a model already made (MakeModel, sim/model.h), e.g. to share its ray caster.
Expected<MissionResult> RunMission(const Model& model, const PlannerFactory& make_planner,
                                   const ProgressCallback& progress = {}, ReplayWriter* replay = nullptr);

}  // namespace si::sim
