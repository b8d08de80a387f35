#include "caric/task_area.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace si::caric {
namespace {

// Splits multiply and subtract lengths: results are exact up to a few ulps of metres-sized numbers.
constexpr double kTol = 1e-9;

OrientedBox Box(const Vec3& center_m, const Vec3& size_m, const Mat3& R_world_box = Mat3::Identity()) {
  OrientedBox box;
  box.center_m = center_m;
  box.size_m = size_m;
  box.R_world_box = R_world_box;
  return box;
}

void ExpectNear(const Vec3& actual, const Vec3& expected, const char* what) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, kTol)
      << what << ": got [" << actual.transpose() << "], expected [" << expected.transpose() << "]";
}

// Checks a task box against the expected centre, size and entry/exit points.
void ExpectTaskBox(const TaskBox& actual, std::size_t source_index, const Vec3& center_m, const Vec3& size_m,
                   const Vec3& entry_m, const Vec3& exit_m) {
  EXPECT_EQ(actual.source_index, source_index);
  ExpectNear(actual.box.center_m, center_m, "centre");
  ExpectNear(actual.box.size_m, size_m, "size");
  ExpectNear(actual.entry_m, entry_m, "entry");
  ExpectNear(actual.exit_m, exit_m, "exit");
}

double VolumeOf(const TaskArea& area) {
  double volume_m3 = 0.0;
  for (const TaskBox& b : area.boxes) volume_m3 += b.box.Volume();
  return volume_m3;
}

Team TeamOfSize(const std::string& leader, std::size_t size) {
  Team team{leader, {}};
  for (std::size_t i = 1; i < size; ++i) team.photographers.push_back(leader + "_p" + std::to_string(i));
  return team;
}

TEST(PrincipalAxisTest, LongestSideWithTiesZThenXThenY) {
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(10, 20, 20))), BoxAxis::kZ);  // y = z = 20: z wins
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(20, 20, 10))), BoxAxis::kX);  // x = y = 20: x wins
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(20, 10, 20))), BoxAxis::kZ);  // x = z = 20: z wins
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(7, 7, 7))), BoxAxis::kZ);     // cube: z
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(5, 30, 10))), BoxAxis::kY);
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(3, 2, 1))), BoxAxis::kX);
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(1, 2, 3))), BoxAxis::kZ);
  // Sides within 1e-6 m of the longest tie (as in map::PrincipalAxis); farther apart they do not.
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(20, 20.0000005, 10))), BoxAxis::kX);
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(20, 20.00001, 10))), BoxAxis::kY);
  // The axis is the box's own: a rotation does not change it.
  EXPECT_EQ(PrincipalAxisOf(Box(Vec3::Zero(), Vec3(5, 30, 10), RotationZ(DegToRad(90)))), BoxAxis::kY);
}

TEST(PrincipalAxisTest, EntryExitPairOfABoxRotated90DegreesAboutZ) {
  // Centre (10,5,2), sides (4,12,6): principal axis y (12 m). Rotated +90 deg about z, the box's y axis
  // points along world -x, so its -y face is at x = 10 + 6 = 16 and its +y face at x = 10 - 6 = 4.
  const OrientedBox box = Box(Vec3(10, 5, 2), Vec3(4, 12, 6), RotationZ(DegToRad(90)));
  const FaceCentres pair = EntryExitPairOf(box);
  ExpectNear(pair.negative_m, Vec3(16, 5, 2), "p1");
  ExpectNear(pair.positive_m, Vec3(4, 5, 2), "p2");
  // Along the box's x (world +y after the rotation), half side 2 m.
  const FaceCentres x_faces = FaceCentresAlong(box, BoxAxis::kX);
  ExpectNear(x_faces.negative_m, Vec3(10, 3, 2), "-x face");
  ExpectNear(x_faces.positive_m, Vec3(10, 7, 2), "+x face");
}

// Three 10 x 4 x 4 boxes in a row along world x, spanning x in [0,10], [20,30], [40,50] at y = 0,
// z = 5, listed out of order: index 0 is the middle one, 1 the far one, 2 the near one. The far one is
// rotated 180 deg about z, so its +x face is the one at world x = 40.
std::vector<OrientedBox> BoxesInARow() {
  return {Box(Vec3(25, 0, 5), Vec3(10, 4, 4)), Box(Vec3(45, 0, 5), Vec3(10, 4, 4), RotationZ(kPi)),
          Box(Vec3(5, 0, 5), Vec3(10, 4, 4))};
}

TEST(GreedyBoxPathTest, ThreeBoxesInARowFromTheNearEnd) {
  // From (-5,0,5): the nearest face is box 2's x = 0 face (5 m) -> enter there, exit at x = 10.
  // From (10,0,5): box 0's x = 20 face (10 m) -> exit at 30. From (30,0,5): box 1's faces at x = 40
  // (10 m, its +x face because of the rotation) and x = 50 (20 m): entered from its +x face.
  const std::vector<TaskBox> path = GreedyBoxPath(BoxesInARow(), Vec3(-5, 0, 5));
  ASSERT_EQ(path.size(), 3u);
  ExpectTaskBox(path[0], 2, Vec3(5, 0, 5), Vec3(10, 4, 4), Vec3(0, 0, 5), Vec3(10, 0, 5));
  ExpectTaskBox(path[1], 0, Vec3(25, 0, 5), Vec3(10, 4, 4), Vec3(20, 0, 5), Vec3(30, 0, 5));
  ExpectTaskBox(path[2], 1, Vec3(45, 0, 5), Vec3(10, 4, 4), Vec3(40, 0, 5), Vec3(50, 0, 5));
  ExpectNear(path[2].entry_m, EntryExitPairOf(path[2].box).positive_m, "box 1 entered at its +x face");
  for (const TaskBox& b : path) EXPECT_EQ(b.axis, BoxAxis::kX);
}

TEST(GreedyBoxPathTest, FromTheFarEndEachBoxIsEnteredAtItsFarFace) {
  // From (60,0,5): box 1's x = 50 face (10 m) -> exit at 40; then box 0 at x = 30 (10 m) -> exit at 20;
  // then box 2 at x = 10 -> exit at 0. Boxes 0 and 2 are entered at their +x faces.
  const std::vector<TaskBox> path = GreedyBoxPath(BoxesInARow(), Vec3(60, 0, 5));
  ASSERT_EQ(path.size(), 3u);
  ExpectTaskBox(path[0], 1, Vec3(45, 0, 5), Vec3(10, 4, 4), Vec3(50, 0, 5), Vec3(40, 0, 5));
  ExpectTaskBox(path[1], 0, Vec3(25, 0, 5), Vec3(10, 4, 4), Vec3(30, 0, 5), Vec3(20, 0, 5));
  ExpectTaskBox(path[2], 2, Vec3(5, 0, 5), Vec3(10, 4, 4), Vec3(10, 0, 5), Vec3(0, 0, 5));
}

TEST(GreedyBoxPathTest, TiesGoToTheLowerIndexThenTheNegativeFace) {
  // Boxes mirrored about the origin: box 0's +x face (x = -5) and box 1's -x face (x = 5) are both
  // 5 m from the start. Box 0 wins (lower index), entered at its +x face; from its exit (x = -15) box 1
  // is entered at x = 5.
  const std::vector<OrientedBox> boxes = {Box(Vec3(-10, 0, 0), Vec3(10, 2, 2)), Box(Vec3(10, 0, 0), Vec3(10, 2, 2))};
  const std::vector<TaskBox> path = GreedyBoxPath(boxes, Vec3::Zero());
  ASSERT_EQ(path.size(), 2u);
  ExpectTaskBox(path[0], 0, Vec3(-10, 0, 0), Vec3(10, 2, 2), Vec3(-5, 0, 0), Vec3(-15, 0, 0));
  ExpectTaskBox(path[1], 1, Vec3(10, 0, 0), Vec3(10, 2, 2), Vec3(5, 0, 0), Vec3(15, 0, 0));
  // Starting at a box's centre both faces are 5 m away: the negative face.
  const std::vector<TaskBox> one = GreedyBoxPath({boxes[1]}, Vec3(10, 0, 0));
  ExpectNear(one[0].entry_m, Vec3(5, 0, 0), "entry");
  EXPECT_TRUE(GreedyBoxPath({}, Vec3::Zero()).empty());
}

// Two 30 x 10 x 10 boxes along world x, faces at x = 0, 30 and x = 40, 70; V = 6000 m^3.
std::vector<OrientedBox> TwoEqualBoxes() {
  return {Box(Vec3(15, 0, 5), Vec3(30, 10, 10)), Box(Vec3(55, 0, 5), Vec3(30, 10, 10))};
}

TEST(SplitPathTest, TeamsOfOneAndTwoCutTheFirstBoxAtTwoThirds) {
  // Team "a" (1 vehicle) gets V/3 = 2000 m^3, team "b" (2 vehicles) 4000 m^3; tolerance 300 m^3.
  // Box 0 (3000 m^3) overshoots 2000 + 300 while nothing is assigned yet (0 < 2000 - 300): split at
  // 2000 / 3000 = 2/3 of its 30 m from the entry face x = 0. "a" gets x in [0,20] (centre 10, 20 m
  // long), "b" gets x in [20,30] (centre 25, 10 m long) entered at the cut, then box 1 whole.
  const std::vector<Team> teams = {TeamOfSize("a", 1), TeamOfSize("b", 2)};
  const TaskAssignment assignment = AssignTaskAreas(TwoEqualBoxes(), teams, Vec3(-10, 0, 5), TaskAreaConfig{});
  ASSERT_EQ(assignment.areas.size(), 2u);
  EXPECT_EQ(assignment.areas[0].team, teams[0]);
  EXPECT_EQ(assignment.areas[1].team, teams[1]);
  ASSERT_EQ(assignment.areas[0].boxes.size(), 1u);
  ASSERT_EQ(assignment.areas[1].boxes.size(), 2u);
  ExpectTaskBox(assignment.areas[0].boxes[0], 0, Vec3(10, 0, 5), Vec3(20, 10, 10), Vec3(0, 0, 5), Vec3(20, 0, 5));
  ExpectTaskBox(assignment.areas[1].boxes[0], 0, Vec3(25, 0, 5), Vec3(10, 10, 10), Vec3(20, 0, 5), Vec3(30, 0, 5));
  ExpectTaskBox(assignment.areas[1].boxes[1], 1, Vec3(55, 0, 5), Vec3(30, 10, 10), Vec3(40, 0, 5), Vec3(70, 0, 5));
  EXPECT_NEAR(VolumeOf(assignment.areas[0]), 2000.0, kTol);
  EXPECT_NEAR(VolumeOf(assignment.areas[1]), 4000.0, kTol);
}

TEST(SplitPathTest, TeamsOfTwoAndOneCutTheSecondBoxAtOneThird) {
  // Team "b" (2 vehicles) first: its share ends at 4000 m^3. Box 0 fits (3000 <= 4300) but leaves it
  // short (3000 < 3700); box 1 overshoots (6000 > 4300): split at (4000 - 3000) / 3000 = 1/3 from its
  // entry x = 40. "b" gets x in [40,50] (centre 45), "a" x in [50,70] (centre 60).
  const std::vector<Team> teams = {TeamOfSize("b", 2), TeamOfSize("a", 1)};
  const TaskAssignment assignment = AssignTaskAreas(TwoEqualBoxes(), teams, Vec3(-10, 0, 5), TaskAreaConfig{});
  ASSERT_EQ(assignment.areas[0].boxes.size(), 2u);
  ASSERT_EQ(assignment.areas[1].boxes.size(), 1u);
  ExpectTaskBox(assignment.areas[0].boxes[0], 0, Vec3(15, 0, 5), Vec3(30, 10, 10), Vec3(0, 0, 5), Vec3(30, 0, 5));
  ExpectTaskBox(assignment.areas[0].boxes[1], 1, Vec3(45, 0, 5), Vec3(10, 10, 10), Vec3(40, 0, 5), Vec3(50, 0, 5));
  ExpectTaskBox(assignment.areas[1].boxes[0], 1, Vec3(60, 0, 5), Vec3(20, 10, 10), Vec3(50, 0, 5), Vec3(70, 0, 5));
}

TEST(SplitPathTest, ARotatedBoxIsSplitInItsOwnFrame) {
  // 30 x 10 x 10 rotated +90 deg about z: its x axis (principal) is world +y, faces at y = -15 and 15.
  // From (0,-100,5) it is entered at y = -15. Teams of 1 and 2 over this one box: the first team's
  // share is 1/3 of it, so the cut is at y = -5; the first part (10 m) is centred at y = -10, the second
  // (20 m) at y = 5; both keep the rotation.
  const Mat3 R = RotationZ(DegToRad(90));
  const OrientedBox box = Box(Vec3(0, 0, 5), Vec3(30, 10, 10), R);
  const TaskAssignment assignment =
      AssignTaskAreas({box}, {TeamOfSize("a", 1), TeamOfSize("b", 2)}, Vec3(0, -100, 5), TaskAreaConfig{});
  ASSERT_EQ(assignment.areas[0].boxes.size(), 1u);
  ASSERT_EQ(assignment.areas[1].boxes.size(), 1u);
  const TaskBox& head = assignment.areas[0].boxes[0];
  const TaskBox& tail = assignment.areas[1].boxes[0];
  ExpectTaskBox(head, 0, Vec3(0, -10, 5), Vec3(10, 10, 10), Vec3(0, -15, 5), Vec3(0, -5, 5));
  ExpectTaskBox(tail, 0, Vec3(0, 5, 5), Vec3(20, 10, 10), Vec3(0, -5, 5), Vec3(0, 15, 5));
  EXPECT_EQ(head.box.R_world_box, R);
  EXPECT_EQ(tail.box.R_world_box, R);
  for (const TaskBox* part : {&head, &tail}) {
    EXPECT_EQ(part->axis, BoxAxis::kX);
    for (const Vec3& corner : part->box.Corners()) EXPECT_TRUE(box.Contains(corner, kTol));
  }
}

// Two boxes 10 x 10 in section along world x with lengths `first_m` and `100 - first_m`: the volume
// is 10000 m^3 whatever the lengths, the share of each of two one-vehicle teams 5000 m^3 and the
// tolerance 500 m^3. Faces at x = 0, first and first + 10, 110.
TaskAssignment TwoSinglesOverBoxesOf(double first_m) {
  const double second_m = 100.0 - first_m;
  const std::vector<OrientedBox> boxes = {Box(Vec3(0.5 * first_m, 0, 0), Vec3(first_m, 10, 10)),
                                          Box(Vec3(first_m + 10 + 0.5 * second_m, 0, 0), Vec3(second_m, 10, 10))};
  return AssignTaskAreas(boxes, {TeamOfSize("a", 1), TeamOfSize("b", 1)}, Vec3(-1, 0, 0), TaskAreaConfig{});
}

TEST(SplitPathTest, ACutWithinTheToleranceOfABoxBoundaryDoesNotSplit) {
  // First box 4700 m^3: the cut at 5000 falls 300 m^3 into the second box, within 500: no split, the
  // first team stops at the boundary (4700 >= 4500).
  const TaskAssignment after = TwoSinglesOverBoxesOf(47.0);
  ASSERT_EQ(after.areas[0].boxes.size(), 1u);
  ASSERT_EQ(after.areas[1].boxes.size(), 1u);
  EXPECT_EQ(after.areas[0].boxes[0].box.size_m, Vec3(47, 10, 10));
  EXPECT_EQ(after.areas[1].boxes[0].box.size_m, Vec3(53, 10, 10));
  // First box 5300 m^3: the cut falls 300 m^3 before its end, within 500: the whole box is the first
  // team's (5300 <= 5500).
  const TaskAssignment before = TwoSinglesOverBoxesOf(53.0);
  ASSERT_EQ(before.areas[0].boxes.size(), 1u);
  ASSERT_EQ(before.areas[1].boxes.size(), 1u);
  EXPECT_EQ(before.areas[0].boxes[0].box.size_m, Vec3(53, 10, 10));
  EXPECT_EQ(before.areas[1].boxes[0].box.size_m, Vec3(47, 10, 10));
}

TEST(SplitPathTest, ACutBeyondTheToleranceSplits) {
  // First box 4400 m^3 (< 4500): the cut falls 600 m^3 into the second box (5600 m^3, 56 m long from
  // x = 54): split at 600 / 5600 = 3/28, i.e. 6 m. The first team gets x in [54,60] (centre 57).
  const TaskAssignment assignment = TwoSinglesOverBoxesOf(44.0);
  ASSERT_EQ(assignment.areas[0].boxes.size(), 2u);
  ASSERT_EQ(assignment.areas[1].boxes.size(), 1u);
  ExpectTaskBox(assignment.areas[0].boxes[1], 1, Vec3(57, 0, 0), Vec3(6, 10, 10), Vec3(54, 0, 0), Vec3(60, 0, 0));
  ExpectTaskBox(assignment.areas[1].boxes[0], 1, Vec3(85, 0, 0), Vec3(50, 10, 10), Vec3(60, 0, 0), Vec3(110, 0, 0));
}

TEST(SplitPathTest, ThreeTeamsShareOneBox) {
  // One 30 x 10 x 10 box (3000 m^3) and three one-vehicle teams: shares end at 1000 and 2000 m^3,
  // tolerance 150 m^3. Cut at 1/3 (x = 10), then the 20 m rest at 1/2 (x = 20): three 10 m parts.
  const TaskAssignment assignment =
      AssignTaskAreas({Box(Vec3(15, 0, 5), Vec3(30, 10, 10))},
                      {TeamOfSize("a", 1), TeamOfSize("b", 1), TeamOfSize("c", 1)}, Vec3(-1, 0, 5), TaskAreaConfig{});
  ASSERT_EQ(assignment.areas.size(), 3u);
  for (std::size_t t = 0; t < 3; ++t) {
    ASSERT_EQ(assignment.areas[t].boxes.size(), 1u);
    const double x0 = 10.0 * static_cast<double>(t);
    ExpectTaskBox(assignment.areas[t].boxes[0], 0, Vec3(x0 + 5, 0, 5), Vec3(10, 10, 10), Vec3(x0, 0, 5),
                  Vec3(x0 + 10, 0, 5));
  }
}

TEST(SplitPathTest, ThreeTeamsOverThreeBoxes) {
  // Three 30 x 10 x 10 boxes along x (faces 0-30, 40-70, 80-110), V = 9000 m^3; teams of 1, 2, 1
  // vehicles: shares end at 2250 and 6750 m^3, tolerance 450 m^3.
  // Team a: box 0 overshoots (3000 > 2700) with nothing assigned: cut at 2250/3000 = 3/4 -> 22.5 m.
  // Team b: the 7.5 m rest of box 0 (750, total 3000), box 1 (total 6000 < 6300, not enough yet),
  //         then box 2 overshoots (9000 > 7200): cut at 750/3000 = 1/4 -> 7.5 m, x in [80,87.5].
  // Team c: the last 22.5 m of box 2.
  const std::vector<OrientedBox> boxes = {Box(Vec3(15, 0, 5), Vec3(30, 10, 10)), Box(Vec3(55, 0, 5), Vec3(30, 10, 10)),
                                          Box(Vec3(95, 0, 5), Vec3(30, 10, 10))};
  const TaskAssignment assignment = AssignTaskAreas(boxes, {TeamOfSize("a", 1), TeamOfSize("b", 2), TeamOfSize("c", 1)},
                                                    Vec3(-1, 0, 5), TaskAreaConfig{});
  ASSERT_EQ(assignment.areas[0].boxes.size(), 1u);
  ASSERT_EQ(assignment.areas[1].boxes.size(), 3u);
  ASSERT_EQ(assignment.areas[2].boxes.size(), 1u);
  const auto& a = assignment.areas[0].boxes;
  const auto& b = assignment.areas[1].boxes;
  const auto& c = assignment.areas[2].boxes;
  ExpectTaskBox(a[0], 0, Vec3(11.25, 0, 5), Vec3(22.5, 10, 10), Vec3(0, 0, 5), Vec3(22.5, 0, 5));
  ExpectTaskBox(b[0], 0, Vec3(26.25, 0, 5), Vec3(7.5, 10, 10), Vec3(22.5, 0, 5), Vec3(30, 0, 5));
  ExpectTaskBox(b[1], 1, Vec3(55, 0, 5), Vec3(30, 10, 10), Vec3(40, 0, 5), Vec3(70, 0, 5));
  ExpectTaskBox(b[2], 2, Vec3(83.75, 0, 5), Vec3(7.5, 10, 10), Vec3(80, 0, 5), Vec3(87.5, 0, 5));
  ExpectTaskBox(c[0], 2, Vec3(98.75, 0, 5), Vec3(22.5, 10, 10), Vec3(87.5, 0, 5), Vec3(110, 0, 5));
  EXPECT_NEAR(VolumeOf(assignment.areas[0]), 2250.0, kTol);
  EXPECT_NEAR(VolumeOf(assignment.areas[1]), 4500.0, kTol);
  EXPECT_NEAR(VolumeOf(assignment.areas[2]), 2250.0, kTol);
}

TEST(SplitPathTest, ASingleTeamGetsTheWholePathUnsplit) {
  const std::vector<TaskBox> path = GreedyBoxPath(BoxesInARow(), Vec3(-5, 0, 5));
  const TaskAssignment assignment = SplitPathAmongTeams(path, {TeamOfSize("solo", 4)}, 0.05);
  ASSERT_EQ(assignment.areas.size(), 1u);
  EXPECT_EQ(assignment.areas[0].boxes, path);
}

TEST(SplitPathTest, NoTeamsOrNoBoxes) {
  EXPECT_TRUE(AssignTaskAreas(BoxesInARow(), {}, Vec3::Zero(), TaskAreaConfig{}).areas.empty());
  const TaskAssignment no_boxes =
      AssignTaskAreas({}, {TeamOfSize("a", 1), TeamOfSize("b", 2)}, Vec3::Zero(), TaskAreaConfig{});
  ASSERT_EQ(no_boxes.areas.size(), 2u);
  EXPECT_EQ(no_boxes.areas[1].team, TeamOfSize("b", 2));
  EXPECT_TRUE(no_boxes.areas[0].boxes.empty());
  EXPECT_TRUE(no_boxes.areas[1].boxes.empty());
}

TEST(SplitPathTest, SplittingPreservesVolumesAndKeepsCutsWithinTheTolerance) {
  // A mixed scene: boxes of different sizes and rotations, teams of 2, 1, 3 vehicles.
  const std::vector<OrientedBox> boxes = {
      Box(Vec3(0, 0, 10), Vec3(20, 8, 6)),
      Box(Vec3(40, 10, 15), Vec3(6, 6, 30), RotationZ(0.3)),
      Box(Vec3(-30, 20, 8), Vec3(12, 25, 9), RotationFromYawPitchRoll(1.0, 0.2, -0.1)),
      Box(Vec3(10, -40, 5), Vec3(3, 3, 3)),
      Box(Vec3(60, -20, 12), Vec3(40, 15, 20), RotationZ(-2.0)),
  };
  const std::vector<Team> teams = {TeamOfSize("a", 2), TeamOfSize("b", 1), TeamOfSize("c", 3)};
  const TaskAreaConfig config;
  const TaskAssignment assignment = AssignTaskAreas(boxes, teams, Vec3(0, 0, 0), config);

  double total_m3 = 0.0;
  for (const OrientedBox& b : boxes) total_m3 += b.Volume();
  const double tolerance_m3 = config.split_tolerance_fraction * total_m3;

  std::vector<double> per_source_m3(boxes.size(), 0.0);
  double cumulative_m3 = 0.0;
  std::size_t vehicles = 0;
  for (std::size_t t = 0; t < teams.size(); ++t) {
    for (const TaskBox& part : assignment.areas[t].boxes) {
      per_source_m3[part.source_index] += part.box.Volume();
      // A part lies inside its source box, with its rotation, and flies along the source's axis.
      const OrientedBox& source = boxes[part.source_index];
      EXPECT_EQ(part.box.R_world_box, source.R_world_box);
      EXPECT_EQ(part.axis, PrincipalAxisOf(source));
      for (const Vec3& corner : part.box.Corners()) EXPECT_TRUE(source.Contains(corner, 1e-6));
    }
    cumulative_m3 += VolumeOf(assignment.areas[t]);
    vehicles += teams[t].Size();
    const double share_end_m3 = total_m3 * static_cast<double>(vehicles) / 6.0;
    EXPECT_LE(std::abs(cumulative_m3 - share_end_m3), tolerance_m3 + 1e-6) << "team " << t;
  }
  EXPECT_NEAR(cumulative_m3, total_m3, 1e-9 * total_m3);
  for (std::size_t i = 0; i < boxes.size(); ++i) EXPECT_NEAR(per_source_m3[i], boxes[i].Volume(), 1e-9 * total_m3);
}

TEST(SplitTaskBoxTest, PartsChainAndRejectFractionsOutsideTheOpenUnitInterval) {
  const TaskBox whole = GreedyBoxPath({Box(Vec3(0, 0, 0), Vec3(4, 4, 40))}, Vec3(0, 0, 100))[0];
  // Principal axis z, entered from the top face (z = 20): a quarter from the entry is z in [10,20].
  const auto [head, tail] = SplitTaskBox(whole, 0.25);
  ExpectTaskBox(head, 0, Vec3(0, 0, 15), Vec3(4, 4, 10), Vec3(0, 0, 20), Vec3(0, 0, 10));
  ExpectTaskBox(tail, 0, Vec3(0, 0, -5), Vec3(4, 4, 30), Vec3(0, 0, 10), Vec3(0, 0, -20));
  EXPECT_THROW(static_cast<void>(SplitTaskBox(whole, 0.0)), std::logic_error);
  EXPECT_THROW(static_cast<void>(SplitTaskBox(whole, 1.0)), std::logic_error);
}

TEST(TaskAreaConfigTest, PresetsAndValidation) {
  EXPECT_EQ(TaskAreaConfig{}.path_start, PathStart::kGcs);
  EXPECT_EQ(TaskAreaConfig::Reference().path_start, PathStart::kFirstExplorer);
  EXPECT_TRUE(TaskAreaConfig{}.Validate().ok());
  EXPECT_TRUE(TaskAreaConfig::Reference().Validate().ok());
  for (const double bad : {0.0, -0.1, 1.0, std::numeric_limits<double>::quiet_NaN()}) {
    TaskAreaConfig config;
    config.split_tolerance_fraction = bad;
    const Status status = config.Validate();
    ASSERT_FALSE(status.ok()) << bad;
    EXPECT_NE(status.error().message.find("split_tolerance_fraction"), std::string::npos);
    EXPECT_THROW(static_cast<void>(AssignTaskAreas(BoxesInARow(), {TeamOfSize("a", 1)}, Vec3::Zero(), config)),
                 std::logic_error);
  }
}

TEST(TaskAreaConfigTest, PathStartPoint) {
  const Vec3 gcs_m(0, 0, 1);
  const std::vector<RosterVehicle> roster = {{"p", Role::kPhotographer, Vec3(1, 1, 0)},
                                             {"e1", Role::kExplorer, Vec3(2, 2, 0)},
                                             {"e2", Role::kExplorer, Vec3(3, 3, 0)}};
  EXPECT_EQ(PathStartPoint(TaskAreaConfig{}, gcs_m, roster), gcs_m);
  EXPECT_EQ(PathStartPoint(TaskAreaConfig::Reference(), gcs_m, roster), Vec3(2, 2, 0));  // first explorer
  EXPECT_EQ(PathStartPoint(TaskAreaConfig::Reference(), gcs_m, {roster[0]}), gcs_m);     // none: the GCS
}

TEST(TaskAssignmentTest, EncodedSize) {
  // Teams "a" (1 vehicle) and "b" (2: "b_p1") from the 1-and-2 split: 1 and 2 boxes.
  // Team a: "a" 2+1, count 2 = 5 -> area: 5 + box count 2 + 1 x 43 = 50.
  // Team b: "b" 2+1, count 2, "b_p1" 2+4 = 11 -> area: 11 + 2 + 2 x 43 = 99.
  // Box: centre 12 + size 12 + quaternion 16 + source index 2 + axis/side 1 = 43. Total 2 + 4 (the
  // revision) + 50 + 99.
  const TaskAssignment assignment =
      AssignTaskAreas(TwoEqualBoxes(), {TeamOfSize("a", 1), TeamOfSize("b", 2)}, Vec3(-10, 0, 5), TaskAreaConfig{});
  EXPECT_EQ(EncodedSizeBytes(assignment), 155u);
  EXPECT_EQ(EncodedSizeBytes(TaskAssignment{}), 6u);  // area count and revision
}

}  // namespace
}  // namespace si::caric
