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

}  // namespace si::sim
