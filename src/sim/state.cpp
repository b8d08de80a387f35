#include "sim/state.h"

#include "sim/model.h"

namespace si::sim {

State MakeInitialState(const Model& model) {
  State state;
  state.board = ScoreBoard(model.vehicles.size(), model.scenario->interest_points().size());
  state.vehicles.resize(model.vehicles.size());
  for (std::size_t i = 0; i < model.vehicles.size(); ++i) {
    const VehicleSpawn& spawn = model.vehicles[i].spawn;
    VehicleSimState& v = state.vehicles[i];
    v.body.position_m = spawn.position_m;
    v.body.yaw_rad = spawn.yaw_rad;
    v.result.name = spawn.name;
    v.result.role = RoleName(spawn.role);
  }
  state.mailboxes.resize(model.roster.size());
  return state;
}

VerticalCylinder BodyOf(const Model& model, const State& state, std::size_t i) {
  return model.vehicles[i].BodyAt(state.vehicles[i].body.position_m);
}

}  // namespace si::sim
