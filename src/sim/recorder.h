#pragma once
// What is kept of a mission while it runs, read from the state after each Step: the 1 Hz score
// timeline, the progress callback, the replay frames (10 Hz, with a decimated sample of the lidar
// returns since the last frame), and at the end the MissionResult.

#include <functional>
#include <utility>
#include <vector>

#include "sim/result.h"

namespace si::sim {

struct Model;
struct State;
class ReplayWriter;

// Called about once per simulated second with the mission time and the current GCS score.
using ProgressCallback = std::function<void(double mission_time_s, double time_limit_s, double score)>;

class Recorder {
 public:
  Recorder(const Model& model, ProgressCallback progress, ReplayWriter* replay);

  // After each Step, with the state it left (the tick it stepped is state.tick - 1).
  void AfterStep(const Model& model, const State& state);

  // The result of the mission so far. `planner_tick_ms` are the CPU times of single planner ticks
  // (reordered); `wall_time_s` is the run's.
  [[nodiscard]] MissionResult Result(const Model& model, const State& state, std::vector<float>& planner_tick_ms,
                                     double wall_time_s) const;

 private:
  ProgressCallback progress_;
  ReplayWriter* replay_;
  std::vector<std::pair<double, double>> timeline_;
  std::vector<Vec3f> lidar_points_;        // since the last frame
  std::vector<double> last_frame_record_;  // the GCS record at the last frame
};

}  // namespace si::sim
