#include "caric/team_assignment.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace si::caric {
namespace {

RosterVehicle Explorer(const std::string& name, const Vec3& p) { return {name, Role::kExplorer, p}; }
RosterVehicle Photographer(const std::string& name, const Vec3& p) { return {name, Role::kPhotographer, p}; }

// Explorers at x = 0 (jurong) and x = 30 (raffles), interleaved with the photographers in the roster.
std::vector<RosterVehicle> TwoTeamRoster() {
  return {Explorer("jurong", Vec3(0, 0, 0)), Photographer("changi", Vec3(5, 0, 0)),
          Photographer("sentosa", Vec3(20, 0, 0)), Explorer("raffles", Vec3(30, 0, 0)),
          Photographer("nanyang", Vec3(15, 0, 0))};
}

TEST(TeamAssignmentTest, PhotographersJoinTheNearestExplorerTiesToTheFirstTeam) {
  const TeamAssignment assignment = AssignTeams(TwoTeamRoster());
  // changi (5,0): 5 m to jurong, 25 m to raffles -> jurong.
  // sentosa (20,0): 20 m to jurong, 10 m to raffles -> raffles.
  // nanyang (15,0): 15 m to both -> the first team, jurong's (jurong comes first in the roster).
  // Members are in roster order: changi before nanyang.
  ASSERT_EQ(assignment.teams.size(), 2u);
  EXPECT_EQ(assignment.teams[0], (Team{"jurong", {"changi", "nanyang"}}));
  EXPECT_EQ(assignment.teams[1], (Team{"raffles", {"sentosa"}}));
  EXPECT_EQ(assignment.teams[0].Size(), 3u);
  EXPECT_EQ(assignment.teams[1].Size(), 2u);
  EXPECT_TRUE(assignment.unassigned.empty());
}

TEST(TeamAssignmentTest, TheFirstTeamIsTheFirstExplorerInTheRoster) {
  // Same positions, raffles listed before jurong: the tie of nanyang now goes to raffles.
  std::vector<RosterVehicle> roster = TwoTeamRoster();
  std::swap(roster[0], roster[3]);
  const TeamAssignment assignment = AssignTeams(roster);
  ASSERT_EQ(assignment.teams.size(), 2u);
  EXPECT_EQ(assignment.teams[0], (Team{"raffles", {"sentosa", "nanyang"}}));
  EXPECT_EQ(assignment.teams[1], (Team{"jurong", {"changi"}}));
}

TEST(TeamAssignmentTest, DistanceIsEuclideanInThreeDimensions) {
  // The photographer at (0,0,9) is 9 m from the explorer at (0,0,0) and 8 m from the one at (8,0,9):
  // it joins "high". Measured in the ground plane only it would have joined "low" (0 m vs 8 m).
  const TeamAssignment assignment =
      AssignTeams({Explorer("low", Vec3(0, 0, 0)), Explorer("high", Vec3(8, 0, 9)), Photographer("p", Vec3(0, 0, 9))});
  EXPECT_EQ(assignment.teams[0], (Team{"low", {}}));
  EXPECT_EQ(assignment.teams[1], (Team{"high", {"p"}}));
}

TEST(TeamAssignmentTest, WithoutExplorersAllPhotographersAreUnassigned) {
  const TeamAssignment assignment = AssignTeams({Photographer("b", Vec3(1, 0, 0)), Photographer("a", Vec3(2, 0, 0))});
  EXPECT_TRUE(assignment.teams.empty());
  EXPECT_EQ(assignment.unassigned, (std::vector<std::string>{"b", "a"}));  // roster order
  EXPECT_FALSE(TeamIndexOf(assignment, "a").has_value());
}

TEST(TeamAssignmentTest, ExplorersAloneAndEmptyRoster) {
  const TeamAssignment alone = AssignTeams({Explorer("e1", Vec3::Zero()), Explorer("e2", Vec3::Zero())});
  EXPECT_EQ(alone.teams, (std::vector<Team>{{"e1", {}}, {"e2", {}}}));
  EXPECT_EQ(AssignTeams({}), TeamAssignment{});
}

TEST(TeamAssignmentTest, DuplicateNamesAreAProgrammerError) {
  EXPECT_THROW(static_cast<void>(AssignTeams({Explorer("x", Vec3::Zero()), Photographer("x", Vec3::Ones())})),
               std::logic_error);
}

TEST(TeamAssignmentTest, TeamIndexOfFindsLeadersAndMembers) {
  const TeamAssignment assignment = AssignTeams(TwoTeamRoster());
  EXPECT_EQ(TeamIndexOf(assignment, "jurong"), 0u);
  EXPECT_EQ(TeamIndexOf(assignment, "nanyang"), 0u);
  EXPECT_EQ(TeamIndexOf(assignment, "raffles"), 1u);
  EXPECT_EQ(TeamIndexOf(assignment, "sentosa"), 1u);
  EXPECT_FALSE(TeamIndexOf(assignment, "gcs").has_value());
}

TEST(TeamAssignmentTest, EncodedSize) {
  const TeamAssignment assignment = AssignTeams(TwoTeamRoster());
  // Team jurong: "jurong" 2+6, count 2, "changi" 2+6, "nanyang" 2+7 = 27.
  // Team raffles: "raffles" 2+7, count 2, "sentosa" 2+7 = 20.
  // Whole: team count 2 + 27 + 20 + unassigned count 2 = 51.
  EXPECT_EQ(EncodedSizeBytes(assignment.teams[0]), 27u);
  EXPECT_EQ(EncodedSizeBytes(assignment.teams[1]), 20u);
  EXPECT_EQ(EncodedSizeBytes(assignment), 51u);
  // Without explorers: team count 2, unassigned count 2, "b" 2+1 = 7.
  EXPECT_EQ(EncodedSizeBytes(AssignTeams({Photographer("b", Vec3::Zero())})), 7u);
}

}  // namespace
}  // namespace si::caric
