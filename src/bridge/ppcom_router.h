#pragma once
// CARIC's ppcom router (docs/caric-rules.md §15.3): a node registers a topic with its targets
// ("all" for every other node); each message it then publishes on that topic is relayed to
// `<topic>/<target>` for every target that is alive and in line of sight of it at that moment,
// never back to itself. Nodes are named and indexed as in the simulator's roster (node 0 the GCS,
// `gcs`), which is also the topology's order. Nothing here needs ROS: the ROS adapter relays what
// Route says.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "sim/comms.h"

namespace si::bridge {

class PpcomRouter {
 public:
  explicit PpcomRouter(std::vector<std::string> nodes) : nodes_(std::move(nodes)) {}

  // Registers (or registers again, replacing the targets) `topic` for `source`. An error names an
  // unknown source or target, or an empty topic name or target list.
  Status Register(const std::string& source, const std::vector<std::string>& targets, const std::string& topic);
  [[nodiscard]] bool Registered(const std::string& source, const std::string& topic) const {
    return topics_.contains({source, topic});
  }

  // The nodes a message published now by `source` on `topic` reaches: its registered targets that are
  // alive and linked to it, in roster order. Empty for a topic it did not register.
  [[nodiscard]] std::vector<std::size_t> Route(const std::string& source, const std::string& topic,
                                               const sim::Topology& topology, const std::vector<bool>& alive) const;

  // The relay topic of a target: "<topic>/<target name>".
  [[nodiscard]] std::string RelayTopic(const std::string& topic, std::size_t target) const {
    return topic + "/" + nodes_[target];
  }
  [[nodiscard]] const std::vector<std::string>& nodes() const { return nodes_; }

 private:
  [[nodiscard]] std::optional<std::size_t> IndexOf(const std::string& name) const;

  std::vector<std::string> nodes_;
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> topics_;  // (source, topic) -> targets
};

}  // namespace si::bridge
