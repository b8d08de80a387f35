#include "run_facts.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace si::cli {
namespace {

bool PlainWord(const std::string& word) {
  return !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '\'';
  });
}

void AddModeTime(std::vector<ModeTime>& modes, const std::string& mode, double seconds) {
  const auto it = std::find_if(modes.begin(), modes.end(), [&](const ModeTime& m) { return m.mode == mode; });
  if (it == modes.end()) {
    modes.push_back({mode, seconds});
  } else {
    it->seconds += seconds;
  }
}

bool LinkedToGcs(const sim::ReplayFrame& frame, std::size_t vehicle) {
  const auto node = static_cast<std::uint16_t>(vehicle + 1);
  return std::any_of(frame.links.begin(), frame.links.end(), [&](const auto& link) {
    return (link.first == 0 && link.second == node) || (link.first == node && link.second == 0);
  });
}

// Entries, modes and link time of vehicle `i`, frame by frame.
void ReadFrames(const sim::Replay& replay, std::size_t i, VehicleFacts& v) {
  std::vector<bool> entered(replay.boxes.size(), false);
  for (std::size_t f = 0; f < replay.frames.size(); ++f) {
    const sim::ReplayFrame& frame = replay.frames[f];
    if (i >= frame.vehicles.size() || !frame.vehicles[i].alive) continue;
    const sim::ReplayVehicle& state = frame.vehicles[i];
    for (std::size_t b = 0; b < replay.boxes.size(); ++b) {
      if (entered[b] || !replay.boxes[b].Contains(state.position_m)) continue;
      entered[b] = true;
      v.entries.push_back({static_cast<int>(b), frame.time_s});
    }
    const double dt = f + 1 < replay.frames.size() ? replay.frames[f + 1].time_s - frame.time_s : 0.0;
    AddModeTime(v.modes, ModeOf(state.status), dt);
    if (LinkedToGcs(frame, i)) v.gcs_link_s += dt;
  }
}

}  // namespace

std::string ModeOf(const std::string& status) {
  std::string mode;
  std::istringstream words(status);
  for (std::string word; words >> word;) {
    const bool last = word.back() == ',' || word.back() == ':';
    if (last) word.pop_back();
    if (!PlainWord(word)) break;
    mode += (mode.empty() ? "" : " ") + word;
    if (last) break;
  }
  if (mode.size() > 3 && mode.ends_with(" to")) mode.resize(mode.size() - 3);
  return mode.empty() ? "(none)" : mode;
}

std::vector<int> PointBoxes(const sim::Replay& replay) {
  std::vector<int> boxes;
  for (const InterestPoint& p : replay.interest_points) {
    int in = -1;
    for (std::size_t b = 0; b < replay.boxes.size() && in < 0; ++b) {
      if (replay.boxes[b].Contains(p.position_m)) in = static_cast<int>(b);
    }
    boxes.push_back(in);
  }
  return boxes;
}

RunFacts ExtractFacts(const RunFolder& run) {
  RunFacts facts;
  for (std::size_t i = 0; i < run.result.vehicles.size(); ++i) {
    const sim::VehicleResult& r = run.result.vehicles[i];
    VehicleFacts v{
        r.name, r.role, r.alive, r.killed_by_fault, r.distance_m, r.best_record_sum, r.messages_sent, r.comm_bytes_sent,
        0.0,    {},     {}};
    ReadFrames(run.replay, i, v);
    facts.vehicles.push_back(std::move(v));
  }
  facts.detected.assign(run.replay.interest_points.size(), false);
  for (const sim::ReplayFrame& frame : run.replay.frames) {
    for (const sim::ReplayDetection& d : frame.detections) {
      if (d.point < facts.detected.size()) facts.detected[d.point] = d.gcs_score > 0.0f;
    }
    for (const sim::ReplayVehicle& v : frame.vehicles) facts.has_status = facts.has_status || !v.status.empty();
  }
  return facts;
}

}  // namespace si::cli
