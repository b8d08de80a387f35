#pragma once
// Task-area assignment, done once by the GCS after the team assignment (docs/caric-rules.md §16.2):
//  1. each box's principal axis is its longest side, and its enter/exit pair the centres of the two
//     faces perpendicular to it;
//  2. a greedy best-first path visits every box: from the start point, take the unvisited box and face
//     nearest to the current point, enter there, and continue from the opposite face;
//  3. the path is cut into consecutive sub-paths, one per team, in proportion to the team's number of
//     vehicles by box volume. A cut that falls inside a box by more than the tolerance splits the box
//     across the principal axis; the part on the entry side goes to the earlier team.
// Pure functions on plain values: the GCS planner calls them on the boxes and the teams it knows.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "caric/team_assignment.h"
#include "core/error.h"
#include "core/math.h"
#include "world/oriented_box.h"

namespace si::caric {

// An axis of a box's own frame (the columns of OrientedBox::R_world_box).
enum class BoxAxis { kX = 0, kY = 1, kZ = 2 };

// The longest side; ties (within map::kPrincipalAxisTieTolerance_m) go to z, then x, then y: the one
// rule of map/box_axes.h, so that the GCS and the submaps pick the same axis.
BoxAxis PrincipalAxisOf(const OrientedBox& box);

// World-frame centres of the two faces perpendicular to `axis`: `negative_m` on the box's -axis side,
// `positive_m` on its +axis side.
struct FaceCentres {
  Vec3 negative_m = Vec3::Zero();
  Vec3 positive_m = Vec3::Zero();
};
FaceCentres FaceCentresAlong(const OrientedBox& box, BoxAxis axis);
// The enter/exit pair (p1, p2) of the paper: the face centres along the principal axis.
FaceCentres EntryExitPairOf(const OrientedBox& box);

// One box of a task area, in the order the team flies them.
struct TaskBox {
  OrientedBox box;               // an input box, or the part of one that a split gave this team
  std::size_t source_index = 0;  // index of the input box it is, or is a part of
  // The axis flown from entry to exit, in the box's frame: the input box's principal axis. A split part
  // keeps it even when it is no longer the part's longest side, so the submap of a part must use this
  // axis, not PrincipalAxisOf(part).
  BoxAxis axis = BoxAxis::kZ;
  Vec3 entry_m = Vec3::Zero();  // world; centre of the face the team enters through
  Vec3 exit_m = Vec3::Zero();   // world; centre of the opposite face, where it continues from
  bool operator==(const TaskBox& other) const = default;
};

// The greedy best-first path through all boxes from `start_m`. Ties (equal distances, compared exactly)
// go to the lower box index, then to the face on the box's negative side.
std::vector<TaskBox> GreedyBoxPath(const std::vector<OrientedBox>& boxes, const Vec3& start_m);

// Splits `task_box` across its axis at `entry_fraction` (in (0, 1)) of its length from the entry face:
// first the part at the entry side, then the rest. Both keep the rotation, the axis and the direction
// of flight; the cut face's centre is the first part's exit and the second part's entry.
std::pair<TaskBox, TaskBox> SplitTaskBox(const TaskBox& task_box, double entry_fraction);

struct TaskArea {
  Team team;
  // In flight order. Empty when the team's whole share lies within the tolerance of one box boundary.
  std::vector<TaskBox> boxes;
  bool operator==(const TaskArea& other) const = default;
};

// The message the GCS sends to every vehicle: one task area per team, in the teams' order (its wire
// size: EncodedSizeBytes below).
struct TaskAssignment {
  static constexpr const char* kTypeName = "caric.assignment";
  std::vector<TaskArea> areas;
  // Raised by the GCS each time it adds a vehicle heard late (gcs_planner.h); vehicles keep the newest.
  std::uint32_t revision = 0;
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
  bool operator==(const TaskAssignment& other) const = default;
};

// True when some team of `assignment` is led by `name` or lists it.
bool AssignmentNames(const TaskAssignment& assignment, const std::string& name);

// Cuts `path` into consecutive task areas, team t's ending where the cumulative volume reaches the
// fraction (vehicles in teams 0..t) / (all vehicles) of the total. A cut within
// `tolerance_fraction` (in (0, 1), checked) x (total volume) of a box boundary moves to that boundary;
// otherwise the box is split there. The last team takes whatever remains, so the volumes add up to the
// total. No teams: no task areas.
TaskAssignment SplitPathAmongTeams(const std::vector<TaskBox>& path, const std::vector<Team>& teams,
                                   double tolerance_fraction);

// Where the greedy path starts.
enum class PathStart {
  kGcs,            // paper: p_1 is the point nearest to the GCS, i.e. the path starts at the GCS
  kFirstExplorer,  // reference code: the position of the roster's first explorer
};

struct TaskAreaConfig {
  PathStart path_start = PathStart::kGcs;
  // A cut closer than this fraction of the total box volume to a box boundary does not split the box:
  // slivers of boxes would each cost a team a transfer and a submap for little volume.
  double split_tolerance_fraction = 0.05;

  // What the authors' reference implementation does.
  static TaskAreaConfig Reference();
  [[nodiscard]] Status Validate() const;
};

// The start point the config asks for. Without an explorer in the roster the GCS position is used (there
// are no teams to assign to then anyway).
Vec3 PathStartPoint(const TaskAreaConfig& config, const Vec3& gcs_position_m, const std::vector<RosterVehicle>& roster);

// GreedyBoxPath from `start_m`, then SplitPathAmongTeams. `config` must be valid (checked).
TaskAssignment AssignTaskAreas(const std::vector<OrientedBox>& boxes, const std::vector<Team>& teams,
                               const Vec3& start_m, const TaskAreaConfig& config);

// Bytes of the assignment on a wire. Per box: centre and size as float32, the rotation as a float32
// quaternion, the source index as uint16 and one byte for the axis and the entry side; the entry and
// exit points are not sent because the receiver recomputes them as face centres. The revision: 4 bytes.
std::size_t EncodedSizeBytes(const TaskAssignment& assignment);

}  // namespace si::caric
