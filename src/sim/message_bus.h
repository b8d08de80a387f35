#pragma once
// The comm graph and the messages that cross it (docs/caric-rules.md §7, §9): the line-of-sight
// topology with its fault cuts and the uploads to the GCS it allows, and the routing of each node's
// outgoing messages to the mailboxes of the nodes it is linked to.

#include <cstddef>
#include <vector>

#include "sim/messages.h"

namespace si::sim {

struct Model;
struct State;

// Recomputes the topology from the vehicles' positions, applies the link cuts of the fault schedule
// (once the mission clock runs) and uploads the records of the alive vehicles linked to the GCS.
void UpdateTopology(const Model& model, State& state);

// Sends `outbox` from roster node `from` over the current topology: each message (its `from` filled
// in) goes to the mailbox of every other alive node it names (or all, for a broadcast) that is
// linked to the sender. Counts the encoded bytes for the sender and the mission.
void RouteMessages(const Model& model, State& state, std::size_t from, std::vector<Message> outbox);

}  // namespace si::sim
