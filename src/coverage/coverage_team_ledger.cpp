#include "coverage/coverage_team_ledger.h"

#include <algorithm>

#include "coverage/coverage_phases.h"
#include "coverage/coverage_vehicle_state.h"
#include "coverage/tour_update.h"

namespace si::coverage {
namespace {

// Another explorer with work: the one heard most recently with the most views left (empty: none).
// `idle`: only those heard recently.
std::string ExplorerWithWork(const CoverageVehicle& v, bool idle) {
  const CoverageTeamLedger& t = v.team;
  std::string best;
  double best_rank = -1e18;
  for (const std::string& e : t.explorers) {
    if (e == t.leader || e == v.name) continue;
    const auto it = t.others.find(e);
    if (it == t.others.end()) continue;
    const double age_s = v.now_s - it->second.heard_s;
    if (idle && age_s > kHeardRecently_s) continue;
    const auto phase = static_cast<CoveragePhase>(it->second.phase);
    const bool mapping = Mapping(phase);
    if (!mapping && it->second.views_left < kWorthSharing) continue;
    const double rank = -age_s + 0.01 * it->second.views_left;
    if (rank > best_rank) {
      best_rank = rank;
      best = e;
    }
  }
  return best;
}

// Joins explorer `explorer` (leaving the one it had as lost if `lost`).
void JoinLeader(CoverageVehicle& v, const std::string& explorer, bool lost) {
  CoverageTeamLedger& t = v.team;
  if (lost) t.lost_leader = static_cast<std::uint8_t>(t.roster_index_of[t.leader]);
  t.leader = explorer;
  // A new explorer's tours and map log start from nothing.
  v.stops.clear();
  v.stop_i = 0;
  v.last_tour_id = 0;
  v.applied_done = 0;
  v.have_tour = false;
  v.map_acknowledged = 0;
  v.first_map_entries = 0;
  v.follow_goal_m = Vec3::Constant(1e18);
  if (v.phase != CoveragePhase::kWait) {
    v.phase = CoveragePhase::kFollow;
    v.phase_started_s = v.now_s;
    v.pilot.ClearPath();
  }
}

}  // namespace

std::uint8_t CoverageTeamLedger::LeaderIndex() const {
  const auto it = roster_index_of.find(leader);
  return leader.empty() || it == roster_index_of.end() ? kNoLeader : static_cast<std::uint8_t>(it->second);
}

bool CoverageTeamLedger::LeaderHasWork(double now_s, double heard_within_s) const {
  const auto it = others.find(leader);
  if (it == others.end() || now_s - it->second.heard_s > heard_within_s) return false;
  const auto phase = static_cast<CoveragePhase>(it->second.phase);
  const bool mapping = Mapping(phase);
  return mapping || phase == CoveragePhase::kProbe ||
         ((phase == CoveragePhase::kTour || phase == CoveragePhase::kUpload) && it->second.views_left >= kWorthSharing);
}

std::vector<Vec3> CoverageTeamLedger::OthersNear(double now_s, double within_s) const {
  std::vector<Vec3> out;
  for (const auto& [name, o] : others) {
    if (now_s - o.heard_s <= within_s) out.push_back(o.position_m);
  }
  return out;
}

void HearTeammate(CoverageVehicle& v, const std::string& from, const msg::Beacon& b) {
  CoverageTeamLedger& t = v.team;
  t.others[from] = HeardVehicle{b.position_m, b.velocity_mps, v.now_s, b.phase, b.views_done, b.views_left};
  if (!v.IsExplorer() || b.leader == kNoLeader) return;
  const auto member = std::find(t.members.begin(), t.members.end(), from);
  const bool mine = b.leader == v.roster_index;
  if (mine && member == t.members.end()) {
    t.members.push_back(from);  // it joins this team, its tours and map from nothing
    t.given.erase(from);
    t.tours.erase(from);
    t.map_share.Forget(from);
  } else if (!mine && member != t.members.end()) {
    t.members.erase(member);  // it has left for another explorer (with nothing left to do here)
    t.tours.erase(from);
  }
  if (mine && b.lost_leader != kNoLeader) {
    const auto e = std::find_if(t.explorers.begin(), t.explorers.end(), [&](const std::string& n) {
      const auto it = t.roster_index_of.find(n);
      return it != t.roster_index_of.end() && it->second == b.lost_leader;
    });
    // Unless this explorer has heard the lost one since (it only flew out of that teammate's sight).
    const auto heard = e != t.explorers.end() ? t.others.find(*e) : t.others.end();
    const bool heard_lately =
        heard != t.others.end() && v.now_s - heard->second.heard_s < v.config.teammate_lost_after_s;
    if (e != t.explorers.end() && !heard_lately) Adopt(v, static_cast<std::size_t>(e - t.explorers.begin()));
  }
}

void HearTourAck(CoverageVehicle& v, const std::string& from, const msg::TourAck& a) {
  CoverageTeamLedger& t = v.team;
  const auto it = t.tours.find(from);
  if (it != t.tours.end() && it->second.id == a.id) {
    std::vector<msg::Stop>& given = t.given[from];
    given = ApplyTour(given, a.done_when_applied, it->second.from_view, it->second.stops);
    t.tours.erase(it);
  }
}

void Adopt(CoverageVehicle& v, std::size_t lost_explorer) {
  CoverageTeamLedger& t = v.team;
  if (lost_explorer >= t.shares.size() || t.adopted.count(lost_explorer) != 0) return;
  if (t.explorers[lost_explorer] == v.name) return;
  t.adopted.insert(lost_explorer);
  AddToRoute(v, t.shares[lost_explorer]);
  using P = CoveragePhase;
  if (v.phase != P::kMap && v.phase != P::kTakeoff && v.phase != P::kStart) {
    // Its mapping is done: back to mapping the lost explorer's boxes, then a final plan again.
    v.final_plan = false;
    v.phase = P::kMap;
    v.phase_started_s = v.now_s;
    v.pilot.ClearPath();
  }
}

void ChooseLeader(CoverageVehicle& v) {
  using P = CoveragePhase;
  const CoverageTeamLedger& t = v.team;
  if (t.explorers.empty()) return;
  const bool out_of_views = v.stop_i >= v.stops.size();
  if (!out_of_views || v.phase == P::kStart || v.out_of_time) return;
  // An explorer helps another once its own mapping and views are done (and its team has none in sight).
  if (v.IsExplorer() && !(v.final_plan && (v.phase == P::kHome || v.phase == P::kIdle || v.phase == P::kFollow)))
    return;
  const auto leader = t.others.find(t.leader);
  const double silent_s = leader != t.others.end() ? v.now_s - leader->second.heard_s : v.now_s;
  const bool helping_none = v.IsExplorer() && t.leader.empty();
  // Lost: not heard for long while this vehicle kept near it (following it) and is near where it was
  // last heard (a live explorer there would be heard).
  const bool near_it = v.phase == P::kFollow;
  const bool near_last_heard = leader != t.others.end() && (leader->second.position_m - v.position_m).norm() <
                                                               2.0 * v.config.follow_distance_m + 5.0;
  const bool lost = near_it && near_last_heard && silent_s > v.config.teammate_lost_after_s;
  const bool idle = helping_none || (leader != t.others.end() && silent_s <= kHeardRecently_s &&
                                     !t.LeaderHasWork(v.now_s, kHeardRecently_s) &&
                                     (v.phase == P::kFollow || v.phase == P::kHome || v.phase == P::kIdle));
  if (!lost && !idle) return;
  const std::string best = ExplorerWithWork(v, idle);
  if (best.empty()) return;
  JoinLeader(v, best, lost);
}

void TakeOverLostTeammates(CoverageVehicle& v) {
  CoverageTeamLedger& t = v.team;
  for (const std::string& m : t.members) {
    if (t.taken_over[m]) continue;
    const auto it = t.others.find(m);
    const auto given = t.given.find(m);
    if (it == t.others.end() || given == t.given.end()) continue;
    const bool was_touring = it->second.phase == static_cast<std::uint8_t>(CoveragePhase::kTour) ||
                             it->second.phase == static_cast<std::uint8_t>(CoveragePhase::kUpload);
    if (!was_touring || v.now_s - it->second.heard_s < v.config.teammate_lost_after_s) continue;
    t.taken_over[m] = true;
    const std::size_t done = std::min<std::size_t>(it->second.views_done, given->second.size());
    v.stops.insert(v.stops.end(), given->second.begin() + static_cast<std::ptrdiff_t>(done), given->second.end());
  }
}

}  // namespace si::coverage
