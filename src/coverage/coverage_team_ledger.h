#pragma once
// A `coverage` vehicle's ledger of the fleet and its team: the roster, the others as last heard, the
// explorers' shares of the boxes, its explorer (leader) and, for an explorer, its photographers, what
// each has of its map, the tours not yet acknowledged, the views each holds and whose rest it flies.
// The team's moves over it (choosing another explorer, adopting a lost explorer's boxes, taking over a
// lost teammate's views, members joining and leaving) are the free functions below.

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/math.h"
#include "coverage/coverage_messages.h"
#include "coverage/mapping_route.h"
#include "map/map_update.h"

namespace si::coverage {

struct CoverageVehicle;

// Another vehicle, as its last beacon said.
struct HeardVehicle {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  double heard_s = -1e9;
  std::uint8_t phase = 0;
  std::uint16_t views_done = 0;
  std::uint16_t views_left = 0;
};

struct CoverageTeamLedger {
  // From the roster.
  std::map<std::string, std::size_t> roster_index_of;
  std::vector<std::string> explorers;           // in roster order
  std::vector<std::vector<BoxCluster>> shares;  // every explorer's clusters
  std::map<std::string, HeardVehicle> others;   // as last heard
  // Photographer: its explorer; explorer: the one it helps once its own work is done.
  std::string leader;
  std::vector<std::string> members;               // explorer: its photographers
  std::set<std::size_t> adopted;                  // lost explorers whose clusters this one took on
  std::uint8_t lost_leader = msg::Beacon::kNone;  // photographer: an explorer it left as lost
  // Explorer: what each member has of its map, its tours until acknowledged, and each member's views as
  // it holds them (its tours as acknowledged, applied as it applied them).
  map::MapShareTracker map_share;
  std::map<std::string, msg::Tour> tours;
  std::map<std::string, std::vector<msg::Stop>> given;
  std::map<std::string, bool> taken_over;  // members whose rest this explorer flies

  [[nodiscard]] std::uint8_t LeaderIndex() const;  // the roster index of leader (msg::Beacon::kNone: none)
  // Its explorer was heard within `heard_within_s` of `now_s`, and maps or has views left to share.
  [[nodiscard]] bool LeaderHasWork(double now_s, double heard_within_s) const;
  // Where the others heard within `within_s` of `now_s` are.
  [[nodiscard]] std::vector<Vec3> OthersNear(double now_s, double within_s) const;
};

// A vehicle's beacon: the vehicle as heard; to an explorer, a photographer joining or leaving its team
// (and the explorer it left as lost, whose boxes this one adopts).
void HearTeammate(CoverageVehicle& v, const std::string& from, const msg::Beacon& b);
// A teammate applied the tour it acknowledges: its views are now those it holds.
void HearTourAck(CoverageVehicle& v, const std::string& from, const msg::TourAck& a);
// An explorer takes on the boxes of explorer `lost_explorer` (index in explorers), mapping them next.
void Adopt(CoverageVehicle& v, std::size_t lost_explorer);
// A photographer out of views whose explorer fell silent nearby, or has nothing left, joins the
// explorer with work it heard most recently.
void ChooseLeader(CoverageVehicle& v);
// Explorer: the views left of teammates lost while touring join its own tour (once per teammate).
void TakeOverLostTeammates(CoverageVehicle& v);

}  // namespace si::coverage
