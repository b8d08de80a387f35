#pragma once
// An explorer's ledger of its team (docs/caric-rules.md §16.5, §16.7): the commands its
// photographers have not acknowledged yet, which box each reported done, who is lost, and the
// regions of lost photographers it inspects itself.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "caric/caric_messages.h"
#include "map/submap.h"

namespace si::caric {

class TeamLedger {
 public:
  // Commands: one pending per member, the latest; sent every tick to members heard recently until
  // acknowledged.
  void Command(const std::string& member, const msg::TeamCommand& command) { pending_[member] = command; }
  [[nodiscard]] bool Pending(const std::string& member) const { return pending_.contains(member); }
  [[nodiscard]] const std::map<std::string, msg::TeamCommand>& pending() const { return pending_; }
  void Withdraw(const std::string& member) { pending_.erase(member); }
  // Clears the member's pending command if `ack` acknowledges it (an older command's ack does not).
  void Acknowledge(const std::string& member, const msg::CommandAck& ack);

  // "Done with my region of `box`" (the latest report counts).
  void ReportDone(const std::string& member, std::int64_t box) { done_[member] = box; }
  [[nodiscard]] bool Done(const std::string& member, std::size_t box) const;

  // Lost: not heard for too long; heard again, it was only out of sight.
  void MarkLost(const std::string& member) { lost_.insert(member); }
  void HeardAgain(const std::string& member) { lost_.erase(member); }
  [[nodiscard]] bool Lost(const std::string& member) const { return lost_.contains(member); }

  // A lost member's region of a box, taken over by the explorer: at most once per (member, box).
  [[nodiscard]] bool TakenOver(const std::string& member, std::size_t box) const {
    return taken_over_.contains({member, box});
  }
  void MarkTakenOver(const std::string& member, std::size_t box) { taken_over_.insert({member, box}); }
  // Regions to inspect after the explorer's own, in the order taken over.
  void QueueRegion(const map::LayerRange& region) { queued_.push_back(region); }
  [[nodiscard]] std::optional<map::LayerRange> PopQueuedRegion();

 private:
  std::map<std::string, msg::TeamCommand> pending_;
  std::map<std::string, std::int64_t> done_;  // member -> box it reported done
  std::set<std::string> lost_;
  std::set<std::pair<std::string, std::size_t>> taken_over_;
  std::vector<map::LayerRange> queued_;
};

}  // namespace si::caric
