#include "sim/message_bus.h"

#include "sim/model.h"
#include "sim/state.h"

namespace si::sim {

void UpdateTopology(const Model& model, State& state) {
  std::vector<CommNode> nodes;
  nodes.reserve(model.roster.size());
  nodes.push_back(CommNode{model.scenario->gcs_position_m(), kGcsAntennaOffset_m, true, model.gcs_body});
  for (std::size_t i = 0; i < model.vehicles.size(); ++i) {
    const VehicleSimState& v = state.vehicles[i];
    nodes.push_back(CommNode{v.body.position_m, model.vehicles[i].model.antenna_offset_m, v.alive, BodyOf(model, state, i)});
  }
  state.topology.Update(*model.caster, nodes, model.config.comm_mode == CommMode::kUnlimited);
  state.profile.topology_rays += state.topology.last_ray_count();
  if (!state.started()) return;
  const FaultSchedule& faults = model.config.faults;
  if (!faults.link_cuts.empty()) {
    const double t = state.mission_time_s();
    for (std::size_t a = 0; a < model.roster.size(); ++a) {
      for (std::size_t b = a + 1; b < model.roster.size(); ++b) {
        if (LinkCutAt(faults, model.roster[a].name, model.roster[b].name, t)) state.topology.Cut(a, b);
      }
    }
  }
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    if (state.vehicles[i].alive && state.topology.Linked(0, i + 1)) state.board.Upload(i);
  }
}

void RouteMessages(const Model& model, State& state, std::size_t from, std::vector<Message> outbox) {
  const std::size_t nodes = model.roster.size();
  for (auto& message : outbox) {
    message.from = model.roster[from].name;
    const std::size_t bytes = EncodedSize(message);
    state.comm_bytes += bytes;
    if (from > 0) {
      state.vehicles[from - 1].result.comm_bytes_sent += bytes;
      ++state.vehicles[from - 1].result.messages_sent;
    }
    for (std::size_t to = 0; to < nodes; ++to) {
      if (to == from) continue;
      if (message.to != kBroadcast && message.to != model.roster[to].name) continue;
      if (to > 0 && !state.vehicles[to - 1].alive) continue;
      if (!state.topology.Linked(from, to)) continue;
      state.mailboxes[to].inbox.push_back(message);
    }
  }
}

}  // namespace si::sim
