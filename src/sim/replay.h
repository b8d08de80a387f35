#pragma once
// The replay file: a versioned little-endian binary record of one mission that a viewer can play back.
// Layout and field meanings: docs/replay-format.md. Written to a temporary name and renamed on Close(),
// so a killed run never leaves a replay that looks complete.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si::sim {

constexpr char kReplayMagic[8] = {'S', 'I', 'R', 'E', 'P', 'L', 'A', 'Y'};
constexpr std::uint32_t kReplayVersion = 2;
// A planner status in a frame: at most this many printable ASCII bytes (PlannerOutput::status).
constexpr std::size_t kMaxStatusBytes = 48;

struct ReplayVehicle {
  Vec3 position_m = Vec3::Zero();
  double yaw_rad = 0.0;
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double gimbal_pitch_rad = 0.0;
  double gimbal_yaw_rad = 0.0;
  bool alive = true;
  std::string status;  // what its planner last reported (mode and target), up to kMaxStatusBytes
};

struct ReplayDetection {
  std::uint32_t point = 0;  // interest-point index
  float gcs_score = 0.0f;   // the GCS record of that point after this frame
};

struct ReplayFrame {
  double time_s = 0.0;                                         // mission time
  double score = 0.0;                                          // GCS score
  std::vector<ReplayVehicle> vehicles;                         // roster order without the GCS
  std::vector<ReplayDetection> detections;                     // GCS records that changed since the last frame
  std::vector<std::pair<std::uint16_t, std::uint16_t>> links;  // node indices, GCS = 0
  std::vector<Vec3f> lidar_points;                             // decimated new lidar hits
};

class ReplayWriter {
 public:
  // `header_json` is the resolved configuration (scenario, fleet, strategy, seed, roster, ...).
  static Expected<std::unique_ptr<ReplayWriter>> Open(const std::filesystem::path& path, const std::string& header_json,
                                                      const Scenario& scenario);
  ~ReplayWriter();
  ReplayWriter(const ReplayWriter&) = delete;
  ReplayWriter& operator=(const ReplayWriter&) = delete;

  void Write(const ReplayFrame& frame);
  // Flushes, checks for write errors and renames into place.
  Status Close();

 private:
  ReplayWriter(std::filesystem::path path, std::filesystem::path tmp);
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::ofstream out_;
  bool closed_ = false;
  std::uint32_t frames_ = 0;
};

struct Replay {
  std::uint32_t version = 0;
  std::string header_json;
  TriangleMesh mesh;
  std::vector<InterestPoint> interest_points;  // positions and normals in float precision
  std::vector<OrientedBox> boxes;
  Vec3 gcs_position_m = Vec3::Zero();
  std::vector<ReplayFrame> frames;
};

// Reads and checks a whole replay; errors name the byte offset and what was expected.
Expected<Replay> ParseReplay(std::string_view bytes, const std::string& source);
Expected<Replay> LoadReplay(const std::filesystem::path& path);

}  // namespace si::sim
