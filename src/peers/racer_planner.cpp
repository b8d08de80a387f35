#include "peers/racer_planner.h"

#include <algorithm>

namespace si::peers {

RacerPlanner::RacerPlanner(const RacerPlannerConfig& config, std::string name)
    : config_(config), explorer_(config.explorer, std::move(name)) {}

void RacerPlanner::Start(const sim::Observation& obs) {
  if (obs.roster != nullptr) {
    for (const auto& entry : *obs.roster) {
      if (entry.role != sim::NodeRole::kGcs) vehicles_.push_back(entry.name);
    }
  }
  const auto it = std::find(vehicles_.begin(), vehicles_.end(), explorer_.name());
  self_ = it == vehicles_.end() ? 0 : static_cast<int>(it - vehicles_.begin());
  cells_ = std::make_unique<CellGrid>(*explorer_.map(), config_.cells.cell_size_m);
  ownership_ = Ownership(InitialOwners(cells_->size(), std::max<std::size_t>(1, vehicles_.size())));
  // Staggered so that two re-balances sharing a vehicle rarely start on the same tick.
  const double n = static_cast<double>(std::max<std::size_t>(1, vehicles_.size()));
  next_rebalance_s_ = obs.time_s + config_.cells.rebalance_period_s * (1.0 + self_ / n);
}

void RacerPlanner::Rebalance(const sim::Observation& obs, std::vector<sim::Message>& outbox) {
  next_rebalance_s_ = obs.time_s + config_.cells.rebalance_period_s;
  const int n = static_cast<int>(vehicles_.size());
  const int higher = n - 1 - self_;
  if (higher <= 0) return;
  const int partner = self_ + 1 + static_cast<int>(rebalances_++ % static_cast<std::size_t>(higher));
  const auto heard = explorer_.peer_positions().find(vehicles_[static_cast<std::size_t>(partner)]);
  if (heard == explorer_.peer_positions().end()) return;
  const std::vector<double> work = cells_->Work(*explorer_.map());
  std::vector<std::size_t> joint;
  for (std::size_t c = 0; c < cells_->size(); ++c) {
    const int owner = ownership_.Owner(c);
    if ((owner == self_ || owner == partner) && work[c] > 0) joint.push_back(c);
  }
  if (joint.empty()) return;
  std::vector<Vec3> centers;
  for (std::size_t c = 0; c < cells_->size(); ++c) centers.push_back(cells_->Center(c));
  const std::vector<bool> mine = BalancePair(joint, centers, work, obs.state.position_m, heard->second);
  msg::CellOwnership claims;
  const std::uint32_t stamp = ownership_.MaxStamp() + 1;
  for (std::size_t k = 0; k < joint.size(); ++k) {
    const auto owner = static_cast<std::uint16_t>(mine[k] ? self_ : partner);
    if (owner == ownership_.Owner(joint[k])) continue;
    const msg::CellClaim claim{static_cast<std::uint32_t>(joint[k]), stamp, owner, static_cast<std::uint16_t>(self_)};
    ownership_.Merge(claim);
    claims.claims.push_back(claim);
  }
  if (claims.claims.empty()) return;
  sim::Message m;
  m.to = sim::kBroadcast;
  m.payload = std::move(claims);
  outbox.push_back(std::move(m));
}

sim::PlannerOutput RacerPlanner::Tick(const sim::Observation& obs) {
  std::vector<sim::Message> outbox;
  explorer_.Sense(obs, outbox);
  if (explorer_.map() == nullptr) return explorer_.Act(obs, {});
  if (!cells_) Start(obs);
  for (const auto& message : obs.inbox) {
    if (const auto* claims = message.payload.As<msg::CellOwnership>()) {
      for (const auto& claim : claims->claims) ownership_.Merge(claim);
    }
  }
  if (obs.time_s + 1e-9 >= next_rebalance_s_) Rebalance(obs, outbox);
  sim::PlannerOutput out = explorer_.Act(obs, [&](const FrontierCluster& cluster) {
    const Vec3 c = cluster.centroid_vox;
    const int cell =
        cells_->CellOf(VoxelIndex{static_cast<int>(c.x()), static_cast<int>(c.y()), static_cast<int>(c.z())});
    const int cell_of_first = cell >= 0 ? cell : cells_->CellOf(cluster.voxels.front());
    return cell_of_first >= 0 && ownership_.Owner(static_cast<std::size_t>(cell_of_first)) == self_;
  });
  out.outbox.insert(out.outbox.end(), outbox.begin(), outbox.end());
  out.status = explorer_.Status();
  return out;
}

}  // namespace si::peers
