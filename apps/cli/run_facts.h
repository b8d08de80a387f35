#pragma once
// What compare reads off one run folder, per vehicle and per interest point: pure functions of the
// loaded result and replay (no files), so that tests can give them runs made by hand.

#include <cstddef>
#include <string>
#include <vector>

#include "run_folder.h"

namespace si::cli {

// A box a vehicle entered: the first replay frame (about 10 Hz) at which it was alive and inside it.
struct BoxEntry {
  int box = 0;  // index in the scenario's box order (shown from 1)
  double time_s = 0.0;
  bool operator==(const BoxEntry&) const = default;
};

// The replay's time (from each frame to the next) a vehicle spent alive in one planner mode.
struct ModeTime {
  std::string mode;
  double seconds = 0.0;
  bool operator==(const ModeTime&) const = default;
};

struct VehicleFacts {
  std::string name;
  std::string role;
  bool alive = true;
  bool killed_by_fault = false;
  double distance_m = 0.0;
  double own_score = 0.0;  // Σ of its own best captures (result.json's best_record_sum)
  std::size_t messages_sent = 0;
  std::size_t bytes_sent = 0;
  double gcs_link_s = 0.0;        // alive and in line of sight of the GCS: when its captures upload
  std::vector<BoxEntry> entries;  // first entries, in the order they happened
  std::vector<ModeTime> modes;    // in the order each mode first appeared
};

struct RunFacts {
  std::vector<VehicleFacts> vehicles;  // the result's order
  std::vector<bool> detected;          // per interest point: its GCS record is > 0 at the end
  bool has_status = false;             // some frame carries a planner status
};

// A planner status's mode: its leading words up to the first one holding a digit or a bracket (a word
// ending in ',' or ':' is the last one kept), without a trailing "to". "explore region box 1/2 to (3,
// 4, 5)" -> "explore region box", "transfer, take-off climb" -> "transfer", "" -> "(none)".
std::string ModeOf(const std::string& status);

// Per interest point of `replay`, the first box (in order) that contains it; -1 for none.
std::vector<int> PointBoxes(const sim::Replay& replay);

RunFacts ExtractFacts(const RunFolder& run);

}  // namespace si::cli
