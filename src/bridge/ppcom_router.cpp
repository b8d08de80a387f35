#include "bridge/ppcom_router.h"

#include <algorithm>

namespace si::bridge {

std::optional<std::size_t> PpcomRouter::IndexOf(const std::string& name) const {
  const auto it = std::find(nodes_.begin(), nodes_.end(), name);
  if (it == nodes_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - nodes_.begin());
}

Status PpcomRouter::Register(const std::string& source, const std::vector<std::string>& targets,
                             const std::string& topic) {
  const std::optional<std::size_t> from = IndexOf(source);
  if (!from) return Error{"ppcom: unknown source node '" + source + "'"};
  if (topic.empty()) return Error{"ppcom: '" + source + "' registered an empty topic name"};
  if (targets.empty()) return Error{"ppcom: '" + source + "' registered topic '" + topic + "' with no target"};
  std::vector<std::size_t> to;
  for (const std::string& target : targets) {
    if (target == "all") {
      for (std::size_t i = 0; i < nodes_.size(); ++i) to.push_back(i);
      continue;
    }
    const std::optional<std::size_t> t = IndexOf(target);
    if (!t)
      return Error{"ppcom: '" + source + "' registered topic '" + topic + "' for unknown target '" + target + "'"};
    to.push_back(*t);
  }
  // Never back to the source; each target once, in roster order.
  std::sort(to.begin(), to.end());
  to.erase(std::unique(to.begin(), to.end()), to.end());
  to.erase(std::remove(to.begin(), to.end(), *from), to.end());
  topics_[{source, topic}] = std::move(to);
  return Ok{};
}

std::vector<std::size_t> PpcomRouter::Route(const std::string& source, const std::string& topic,
                                            const sim::Topology& topology, const std::vector<bool>& alive) const {
  std::vector<std::size_t> out;
  const auto it = topics_.find({source, topic});
  const std::optional<std::size_t> from = IndexOf(source);
  if (it == topics_.end() || !from || *from >= topology.size() || *from >= alive.size() || !alive[*from]) return out;
  for (const std::size_t target : it->second) {
    if (target < topology.size() && target < alive.size() && alive[target] && topology.Linked(*from, target))
      out.push_back(target);
  }
  return out;
}

}  // namespace si::bridge
