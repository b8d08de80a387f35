#include "sim/planner.h"

namespace si::sim {

const char* NodeRoleName(NodeRole role) {
  switch (role) {
    case NodeRole::kGcs:
      return "gcs";
    case NodeRole::kExplorer:
      return "explorer";
    case NodeRole::kPhotographer:
      return "photographer";
  }
  return "?";
}

std::uint64_t NodeSeed(std::uint64_t mission_seed, std::size_t node) {
  // SplitMix64 (Steele, Lea, Flood 2014) of the mission seed advanced by node + 1 steps.
  std::uint64_t z = mission_seed + 0x9e3779b97f4a7c15ull * (static_cast<std::uint64_t>(node) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace si::sim
