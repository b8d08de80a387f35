#include "caric/caric_team_ledger.h"

namespace si::caric {

void TeamLedger::Acknowledge(const std::string& member, const msg::CommandAck& ack) {
  const auto it = pending_.find(member);
  if (it != pending_.end() && ack.Acknowledges(it->second)) pending_.erase(it);
}

bool TeamLedger::Done(const std::string& member, std::size_t box) const {
  const auto it = done_.find(member);
  return it != done_.end() && it->second == static_cast<std::int64_t>(box);
}

std::optional<map::LayerRange> TeamLedger::PopQueuedRegion() {
  if (queued_.empty()) return std::nullopt;
  const map::LayerRange region = queued_.front();
  queued_.erase(queued_.begin());
  return region;
}

}  // namespace si::caric
