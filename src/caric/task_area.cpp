#include "caric/task_area.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/check.h"
#include "map/box_axes.h"

namespace si::caric {
namespace {

Eigen::Index IndexOf(BoxAxis axis) { return static_cast<Eigen::Index>(axis); }

// Wire layout (see EncodedSizeBytes in the header).
constexpr std::size_t kAreaCountBytes = 2;
constexpr std::size_t kTaskBoxBytes = 3 * 4 + 3 * 4 + 4 * 4 + 2 + 1;

}  // namespace

BoxAxis PrincipalAxisOf(const OrientedBox& box) { return static_cast<BoxAxis>(map::PrincipalAxis(box)); }

FaceCentres FaceCentresAlong(const OrientedBox& box, BoxAxis axis) {
  const map::EntryExit faces = map::EntryExitAlong(box, static_cast<int>(IndexOf(axis)), false);
  return FaceCentres{faces.entry_W_m, faces.exit_W_m};
}

FaceCentres EntryExitPairOf(const OrientedBox& box) { return FaceCentresAlong(box, PrincipalAxisOf(box)); }

std::vector<TaskBox> GreedyBoxPath(const std::vector<OrientedBox>& boxes, const Vec3& start_m) {
  std::vector<FaceCentres> faces;
  faces.reserve(boxes.size());
  for (const OrientedBox& box : boxes) faces.push_back(EntryExitPairOf(box));

  std::vector<bool> visited(boxes.size(), false);
  std::vector<TaskBox> path;
  path.reserve(boxes.size());
  Vec3 current_m = start_m;
  for (std::size_t step = 0; step < boxes.size(); ++step) {
    std::size_t best_index = 0;
    bool best_enters_negative = true;
    double best_distance_sq_m2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if (visited[i]) continue;
      // Strict < in the order (index, negative face, positive face) gives the documented tie rule.
      const double negative_sq_m2 = (faces[i].negative_m - current_m).squaredNorm();
      if (negative_sq_m2 < best_distance_sq_m2) {
        best_index = i;
        best_enters_negative = true;
        best_distance_sq_m2 = negative_sq_m2;
      }
      const double positive_sq_m2 = (faces[i].positive_m - current_m).squaredNorm();
      if (positive_sq_m2 < best_distance_sq_m2) {
        best_index = i;
        best_enters_negative = false;
        best_distance_sq_m2 = positive_sq_m2;
      }
    }
    visited[best_index] = true;
    const FaceCentres& f = faces[best_index];
    TaskBox visit{boxes[best_index], best_index, PrincipalAxisOf(boxes[best_index]),
                  best_enters_negative ? f.negative_m : f.positive_m,
                  best_enters_negative ? f.positive_m : f.negative_m};
    current_m = visit.exit_m;
    path.push_back(visit);
  }
  return path;
}

std::pair<TaskBox, TaskBox> SplitTaskBox(const TaskBox& task_box, double entry_fraction) {
  SI_CHECK(entry_fraction > 0.0 && entry_fraction < 1.0, "entry_fraction must be in (0, 1)");
  const Eigen::Index k = IndexOf(task_box.axis);
  const double length_m = task_box.box.size_m[k];
  const Vec3 direction = (task_box.exit_m - task_box.entry_m).normalized();
  // The second length is the remainder so that the two parts add up to the whole length exactly.
  const double head_length_m = entry_fraction * length_m;
  const double tail_length_m = length_m - head_length_m;
  const Vec3 cut_m = task_box.entry_m + head_length_m * direction;

  TaskBox head = task_box;
  head.box.size_m[k] = head_length_m;
  head.box.center_m = task_box.entry_m + 0.5 * head_length_m * direction;
  head.exit_m = cut_m;

  TaskBox tail = task_box;
  tail.box.size_m[k] = tail_length_m;
  tail.box.center_m = cut_m + 0.5 * tail_length_m * direction;
  tail.entry_m = cut_m;
  return {head, tail};
}

TaskAssignment SplitPathAmongTeams(const std::vector<TaskBox>& path, const std::vector<Team>& teams,
                                   double tolerance_fraction) {
  SI_CHECK(tolerance_fraction > 0.0 && tolerance_fraction < 1.0, "tolerance_fraction must be in (0, 1)");
  TaskAssignment assignment;
  for (const Team& team : teams) assignment.areas.push_back(TaskArea{team, {}});
  if (teams.empty()) return assignment;

  double total_volume_m3 = 0.0;
  for (const TaskBox& visit : path) total_volume_m3 += visit.box.Volume();
  std::size_t total_vehicles = 0;
  for (const Team& team : teams) total_vehicles += team.Size();
  const double tolerance_m3 = tolerance_fraction * total_volume_m3;

  // Where team t's share ends, as a cumulative volume along the path.
  const auto share_end_of = [&](std::size_t vehicles_up_to_t) {
    return total_volume_m3 * static_cast<double>(vehicles_up_to_t) / static_cast<double>(total_vehicles);
  };
  std::size_t team = 0;
  std::size_t vehicles_up_to_team = teams[0].Size();
  double share_end_m3 = share_end_of(vehicles_up_to_team);
  double assigned_m3 = 0.0;
  const auto next_team = [&] {
    ++team;
    vehicles_up_to_team += teams[team].Size();
    share_end_m3 = share_end_of(vehicles_up_to_team);
  };

  for (const TaskBox& visit : path) {
    TaskBox rest = visit;
    // One box may be cut several times when it holds the shares of several teams.
    while (true) {
      std::vector<TaskBox>& boxes = assignment.areas[team].boxes;
      const double volume_m3 = rest.box.Volume();
      if (team + 1 == teams.size() || assigned_m3 + volume_m3 <= share_end_m3 + tolerance_m3) {
        boxes.push_back(rest);
        assigned_m3 += volume_m3;
        if (team + 1 < teams.size() && assigned_m3 >= share_end_m3 - tolerance_m3) next_team();
        break;
      }
      if (assigned_m3 >= share_end_m3 - tolerance_m3) {
        // The cut is within the tolerance after the entry face: the whole box goes to the next team.
        next_team();
        continue;
      }
      auto [head, tail] = SplitTaskBox(rest, (share_end_m3 - assigned_m3) / volume_m3);
      assigned_m3 += head.box.Volume();
      boxes.push_back(head);
      next_team();
      rest = tail;
    }
  }
  return assignment;
}

TaskAreaConfig TaskAreaConfig::Reference() {
  TaskAreaConfig config;
  config.path_start = PathStart::kFirstExplorer;
  return config;
}

Status TaskAreaConfig::Validate() const {
  // > 0: with no tolerance a cut a rounding error away from a box boundary would split off a sliver.
  if (!(split_tolerance_fraction > 0.0 && split_tolerance_fraction < 1.0)) {
    std::ostringstream s;
    s << "task area: split_tolerance_fraction must be in (0, 1), got " << split_tolerance_fraction;
    return Error{s.str()};
  }
  return Ok{};
}

Vec3 PathStartPoint(const TaskAreaConfig& config, const Vec3& gcs_position_m,
                    const std::vector<RosterVehicle>& roster) {
  if (config.path_start == PathStart::kFirstExplorer) {
    for (const RosterVehicle& vehicle : roster) {
      if (vehicle.role == Role::kExplorer) return vehicle.start_position_m;
    }
  }
  return gcs_position_m;
}

TaskAssignment AssignTaskAreas(const std::vector<OrientedBox>& boxes, const std::vector<Team>& teams,
                               const Vec3& start_m, const TaskAreaConfig& config) {
  const Status valid = config.Validate();
  SI_CHECK(valid.ok(), valid.ok() ? "" : valid.error().message);
  return SplitPathAmongTeams(GreedyBoxPath(boxes, start_m), teams, config.split_tolerance_fraction);
}

std::size_t EncodedSizeBytes(const TaskAssignment& assignment) {
  std::size_t bytes = kAreaCountBytes + sizeof(assignment.revision);
  for (const TaskArea& area : assignment.areas) {
    bytes += EncodedSizeBytes(area.team) + kAreaCountBytes + area.boxes.size() * kTaskBoxBytes;
  }
  return bytes;
}

bool AssignmentNames(const TaskAssignment& assignment, const std::string& name) {
  for (const TaskArea& area : assignment.areas) {
    if (area.team.leader == name) return true;
    const auto& p = area.team.photographers;
    if (std::find(p.begin(), p.end(), name) != p.end()) return true;
  }
  return false;
}

std::size_t TaskAssignment::EncodedSizeBytes() const { return ::si::caric::EncodedSizeBytes(*this); }

}  // namespace si::caric
