#pragma once
// The ROS 1 node of `swarm-inspect ros` (docs/caric-rules.md §15): it steps the simulator through a
// bridge::CaricBridge (seen through BridgePort) in sim time and serves CARIC's topics per vehicle, the
// GCS's box vertices, /clock and the ppcom service /create_ppcom_topic. Only ros_node.cpp includes ROS
// headers (as C++17: see bridge_port.h); it is built with -DSI_ROS=ON (scripts/install-ros-deps.sh).
// This header is C++17 too.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "bridge_port.h"

namespace si::rosnode {

struct ServeOptions {
  // Target real-time factor: simulated seconds per wall second (0: as fast as the bridge can step).
  double rate = 1.0;
  // How long to wait for the nodes before the first tick, in wall seconds (they register with ppcom,
  // subscribe and advertise; the clock stands still at 0 meanwhile).
  double startup_wait_s = 0.0;
};

struct ServeStats {
  double wall_s = 0.0;         // from the first tick to the last
  double achieved_rate = 0.0;  // simulated seconds per wall second
  std::size_t late_ticks = 0;  // ticks stepped more than 0.1 s of sim time behind the target rate
  std::size_t ticks = 0;
  std::size_t relayed = 0;                          // ppcom messages republished to a target
  std::size_t relays_dropped = 0;                   // of those, replaced in a relay's queue of 1 before a tick
  std::size_t unrouted = 0;                         // ppcom messages from a publisher that registered no topic
  std::vector<std::string> registrations;           // "source -> targets on topic (type)", in order
  std::map<std::string, std::size_t> relayed_to;    // per relay topic ("<topic>/<target>")
  std::map<std::string, std::size_t> relayed_from;  // per source and topic ("<source> <topic>")
  std::map<std::string, std::size_t> dropped_to;    // per relay topic with drops
  bool stopped_by_signal = false;                   // SIGINT or SIGTERM ended the mission before its time limit
};

// Initialises roscpp (once) and asks the master at ROS_MASTER_URI whether it is there. False, with the
// reason in `error`, when it is not: checked before the mission's files are opened.
bool MasterReachable(std::string& error);

// Connects to the ROS master (ROS_MASTER_URI), sets /use_sim_time, serves until the bridge's time
// limit or SIGINT/SIGTERM, then shuts the node down. False, with the reason in `error`, when there is
// no master.
bool Serve(BridgePort& bridge, const ServeOptions& options, ServeStats& stats, std::string& error);

}  // namespace si::rosnode
