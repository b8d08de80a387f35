#include "search/astar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "search/priority.h"
#include "search/test_grid.h"

namespace si::search {
namespace {

using testing::ExpectValidPath;
using testing::TestGrid;

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt2 = std::numbers::sqrt2;
const double kSqrt3 = std::numbers::sqrt3;

double StepCost(const VoxelIndex& step, const AStarConfig& config) {
  const int axes = (step.x != 0 ? 1 : 0) + (step.y != 0 ? 1 : 0) + (step.z != 0 ? 1 : 0);
  return axes == 1 ? config.face_step_cost : (axes == 2 ? config.edge_step_cost : config.corner_step_cost);
}

// The cheapest cost from `start` to every voxel: a textbook Dijkstra over an ordered set of
// (cost, voxel offset), no heuristic, no integer costs, no tie-breaking that matters.
std::vector<double> BruteForceCosts(const TestGrid& grid, const VoxelIndex& start,
                                    const std::vector<VoxelIndex>& temporary, const AStarConfig& config) {
  std::vector<double> cost(grid.Size(), kInf);
  std::set<std::pair<double, std::size_t>> open;
  cost[grid.Offset(start)] = 0.0;
  open.insert({0.0, grid.Offset(start)});
  while (!open.empty()) {
    const auto [c, i] = *open.begin();
    open.erase(open.begin());
    const VoxelIndex v = grid.VoxelAt(i);
    for (const VoxelIndex& step : map::AllNeighbours()) {
      const VoxelIndex n = v + step;
      if (!grid.bounds().Contains(n) || grid.Blocked(n) || testing::Contains(temporary, n)) continue;
      if (!config.allow_corner_cutting) {
        // Every voxel the step passes by: each of its axes changed or not, but not none or all.
        bool cuts = false;
        for (int dx = 0; dx <= 1; ++dx) {
          for (int dy = 0; dy <= 1; ++dy) {
            for (int dz = 0; dz <= 1; ++dz) {
              const VoxelIndex partial{dx * step.x, dy * step.y, dz * step.z};
              if (partial == VoxelIndex{0, 0, 0} || partial == step) continue;
              const VoxelIndex p = v + partial;
              cuts = cuts || !grid.bounds().Contains(p) || grid.Blocked(p);
            }
          }
        }
        if (cuts) continue;
      }
      const std::size_t j = grid.Offset(n);
      const double through = c + StepCost(step, config);
      if (through < cost[j]) {
        open.erase({cost[j], j});
        cost[j] = through;
        open.insert({through, j});
      }
    }
  }
  return cost;
}

VoxelIndex RandomFreeVoxel(const TestGrid& grid, std::mt19937& rng) {
  for (;;) {
    const VoxelIndex v = grid.VoxelAt(rng() % grid.Size());
    if (!grid.Blocked(v)) return v;
  }
}

struct RandomCase {
  TestGrid grid;
  VoxelIndex start;
  VoxelIndex goal;
  std::vector<VoxelIndex> temporary;
};

// 12 x 12 x 6 grids: cases 0..299 with 25 % obstacles (almost always connected), 300..399 with 80 %
// (often not). Start and goal free; three temporary obstacles anywhere (the goal or start included).
RandomCase MakeCase(int index) {
  const auto seed = static_cast<std::uint32_t>(index + 1);
  RandomCase c{TestGrid::Random(12, 12, 6, index < 300 ? 25 : 80, seed), {}, {}, {}};
  std::mt19937 rng(seed + 7919);
  c.start = RandomFreeVoxel(c.grid, rng);
  c.goal = RandomFreeVoxel(c.grid, rng);
  for (int k = 0; k < 3; ++k) c.temporary.push_back(c.grid.VoxelAt(rng() % c.grid.Size()));
  return c;
}

TEST(AStarTest, PaperCostsAreOptimalOnRandomGrids) {
  AStarConfig config;
  config.max_expansions = 100000;
  int found = 0;
  int no_path = 0;
  int goal_blocked = 0;
  for (int i = 0; i < 400; ++i) {
    SCOPED_TRACE(i);
    const RandomCase c = MakeCase(i);
    const AStarResult result = FindPath(c.grid.View(), c.start, c.goal, c.temporary, config);
    if (testing::Contains(c.temporary, c.goal)) {
      EXPECT_EQ(result.status, SearchStatus::kGoalBlocked);
      ++goal_blocked;
      continue;
    }
    const double optimum = BruteForceCosts(c.grid, c.start, c.temporary, config)[c.grid.Offset(c.goal)];
    if (optimum == kInf) {
      EXPECT_EQ(result.status, SearchStatus::kNoPath);
      EXPECT_TRUE(result.path.empty());
      ++no_path;
      continue;
    }
    ASSERT_EQ(result.status, SearchStatus::kFound);
    ExpectValidPath(result.path, c.grid, c.start, c.goal, c.temporary);
    // The search sums costs rounded to 2^-20: a path can only lose by that rounding per step.
    EXPECT_NEAR(result.cost, optimum, 1e-5);
    EXPECT_NEAR(result.cost, PathCost(result.path, config), 1e-12);
    ++found;
  }
  // The cases exercise every outcome.
  EXPECT_GT(found, 300);
  EXPECT_GT(no_path, 10);
  EXPECT_GT(goal_blocked, 0);
}

TEST(AStarTest, WithoutCornerCuttingStillOptimalOnRandomGrids) {
  AStarConfig config;
  config.max_expansions = 100000;
  config.allow_corner_cutting = false;
  int found = 0;
  int costlier = 0;
  for (int i = 0; i < 400; ++i) {
    SCOPED_TRACE(i);
    const RandomCase c = MakeCase(i);
    if (testing::Contains(c.temporary, c.goal)) continue;
    const AStarResult result = FindPath(c.grid.View(), c.start, c.goal, c.temporary, config);
    const double optimum = BruteForceCosts(c.grid, c.start, c.temporary, config)[c.grid.Offset(c.goal)];
    if (optimum == kInf) {
      EXPECT_NE(result.status, SearchStatus::kFound);
      continue;
    }
    ASSERT_EQ(result.status, SearchStatus::kFound);
    ExpectValidPath(result.path, c.grid, c.start, c.goal, c.temporary);
    EXPECT_NEAR(result.cost, optimum, 1e-5);
    // No step of the path passes by a blocked voxel.
    for (std::size_t k = 1; k < result.path.size(); ++k) {
      const VoxelIndex step = result.path[k] - result.path[k - 1];
      for (int mask = 1; mask < 7; ++mask) {
        const VoxelIndex partial{(mask & 1) ? step.x : 0, (mask & 2) ? step.y : 0, (mask & 4) ? step.z : 0};
        if (partial == step || partial == VoxelIndex{0, 0, 0}) continue;
        EXPECT_FALSE(c.grid.Blocked(result.path[k - 1] + partial));
      }
    }
    AStarConfig cutting = config;
    cutting.allow_corner_cutting = true;
    if (result.cost > FindPath(c.grid.View(), c.start, c.goal, c.temporary, cutting).cost + 1e-9) ++costlier;
    ++found;
  }
  EXPECT_GT(found, 250);
  EXPECT_GT(costlier, 10);  // the rule does change paths
}

// Worked by hand: (1, 0, 0) and (0, 1, 0) blocked in a 2 x 2 x 2 grid. From (0, 0, 0) to (1, 1, 0) the
// diagonal (cost sqrt 2) passes between them. Without it: up, the diagonal at z = 1, down: 2 + sqrt 2.
// (The corner steps (0,0,0)->(1,1,1) and (0,0,1)->(1,1,0) pass by a blocked voxel too.)
TEST(AStarTest, CornerCuttingByHand) {
  TestGrid grid(2, 2, 2);
  grid.Block({1, 0, 0});
  grid.Block({0, 1, 0});
  AStarConfig config;
  AStarResult r = FindPath(grid.View(), {0, 0, 0}, {1, 1, 0}, {}, config);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_NEAR(r.cost, kSqrt2, 1e-9);
  config.allow_corner_cutting = false;
  r = FindPath(grid.View(), {0, 0, 0}, {1, 1, 0}, {}, config);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_NEAR(r.cost, 2.0 + kSqrt2, 1e-9);
  EXPECT_EQ(r.path, (std::vector<VoxelIndex>{{0, 0, 0}, {0, 0, 1}, {1, 1, 1}, {1, 1, 0}}));
}

// A direction-dependent rule (coverage: no step down into unseen space) leaves the voxel open to others.
TEST(AStarTest, StepBlockedSteersWithoutClosingVoxels) {
  TestGrid grid(3, 1, 3);
  GridView view = grid.View();
  view.step_blocked = [](const VoxelIndex& from, const VoxelIndex& to) { return to.z < from.z && to.x != 2; };
  const AStarResult r = FindPath(view, {0, 0, 2}, {0, 0, 0}, {}, AStarConfig{});
  ASSERT_EQ(r.status, SearchStatus::kFound);
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_FALSE(view.step_blocked(r.path[i - 1], r.path[i]));
  EXPECT_EQ(r.path.back(), (VoxelIndex{0, 0, 0}));  // entered at last from the side
}

TEST(AStarTest, ReferencePresetFindsValidPathsWhereverOneExists) {
  const AStarConfig config = AStarConfig::Reference();
  int longer = 0;
  for (int i = 0; i < 400; ++i) {
    SCOPED_TRACE(i);
    const RandomCase c = MakeCase(i);
    if (testing::Contains(c.temporary, c.goal)) continue;
    const AStarResult result = FindPath(c.grid.View(), c.start, c.goal, c.temporary, config);
    const double optimum = BruteForceCosts(c.grid, c.start, c.temporary, config)[c.grid.Offset(c.goal)];
    // 864 voxels, none expanded twice: the 1000-expansion limit cannot bind.
    EXPECT_LE(result.expansions, 864);
    if (optimum == kInf) {
      EXPECT_EQ(result.status, SearchStatus::kNoPath);
      continue;
    }
    ASSERT_EQ(result.status, SearchStatus::kFound);
    ExpectValidPath(result.path, c.grid, c.start, c.goal, c.temporary);
    EXPECT_GE(result.cost, optimum);  // integer costs: exact
    if (result.cost > optimum) ++longer;
  }
  // The inadmissible 10 x Manhattan heuristic does give longer paths sometimes: the reason the paper
  // preset uses the octile one.
  EXPECT_GT(longer, 0);
}

TEST(AStarTest, ExpansionLimitIsRespected) {
  // Random start-goal pairs are a few steps apart and the search dives straight in free space, so a
  // tight limit is needed to see both outcomes.
  AStarConfig config;
  config.max_expansions = 6;
  int limited = 0;
  int found = 0;
  for (int i = 0; i < 400; ++i) {
    SCOPED_TRACE(i);
    const RandomCase c = MakeCase(i);
    const AStarResult result = FindPath(c.grid.View(), c.start, c.goal, c.temporary, config);
    EXPECT_LE(result.expansions, 6);
    if (result.status == SearchStatus::kLimitReached) {
      EXPECT_EQ(result.expansions, 6);
      EXPECT_TRUE(result.path.empty());
      ++limited;
    } else if (result.status == SearchStatus::kFound) {
      // Whatever it finds within the limit is still optimal.
      EXPECT_NEAR(result.cost, BruteForceCosts(c.grid, c.start, c.temporary, config)[c.grid.Offset(c.goal)], 1e-5);
      ++found;
    }
  }
  EXPECT_GT(limited, 50);
  EXPECT_GT(found, 50);
}

TEST(AStarTest, StraightLineTakesOneExpansionPerStep) {
  // (0,0,0) -> (5,0,0) in free space: only the next voxel on the line keeps f = 5, so the search
  // expands the start and (1..4, 0, 0), then pops the goal.
  const TestGrid grid(8, 3, 3);
  AStarConfig config;
  const AStarResult result = FindPath(grid.View(), {0, 0, 0}, {5, 0, 0}, {}, config);
  ASSERT_EQ(result.status, SearchStatus::kFound);
  EXPECT_EQ(result.expansions, 5);
  EXPECT_DOUBLE_EQ(result.cost, 5.0);
  EXPECT_EQ(result.path.size(), 6u);

  config.max_expansions = 5;
  EXPECT_EQ(FindPath(grid.View(), {0, 0, 0}, {5, 0, 0}, {}, config).status, SearchStatus::kFound);
  config.max_expansions = 4;
  const AStarResult limited = FindPath(grid.View(), {0, 0, 0}, {5, 0, 0}, {}, config);
  EXPECT_EQ(limited.status, SearchStatus::kLimitReached);
  EXPECT_EQ(limited.expansions, 4);
  EXPECT_TRUE(limited.path.empty());
}

TEST(AStarTest, ExactTiesDiveStraightToTheGoal) {
  // (0,0,0) -> (9,5,2): |d| sorted 9, 5, 2, so an optimal path has 2 corner, 3 edge and 4 face steps,
  // cost 2 sqrt3 + 3 sqrt2 + 4, in any order. Every voxel of every such path has the same integer f; the
  // tie-break on larger g then expands one voxel per step.
  const TestGrid grid(10, 6, 3);
  const AStarResult result = FindPath(grid.View(), {0, 0, 0}, {9, 5, 2}, {}, AStarConfig{});
  ASSERT_EQ(result.status, SearchStatus::kFound);
  EXPECT_NEAR(result.cost, 2 * kSqrt3 + 3 * kSqrt2 + 4, 1e-12);
  EXPECT_EQ(result.path.size(), 10u);
  EXPECT_EQ(result.expansions, 9);
}

TEST(AStarTest, EnclosedGoalHasNoPath) {
  // Goal (2,2,2) of a free 5x5x5 grid walled in by its 26 neighbours: all the other 125 - 27 = 98
  // voxels are expanded, then the open set runs dry.
  TestGrid grid(5, 5, 5);
  for (const VoxelIndex& step : map::AllNeighbours()) grid.Block(VoxelIndex{2, 2, 2} + step);
  const AStarResult result = FindPath(grid.View(), {0, 0, 0}, {2, 2, 2}, {}, AStarConfig{});
  EXPECT_EQ(result.status, SearchStatus::kNoPath);
  EXPECT_EQ(result.expansions, 98);
  EXPECT_TRUE(result.path.empty());
}

TEST(AStarTest, BlockedOrOutOfBoundsEndsAreReported) {
  TestGrid grid(4, 4, 4);
  grid.Block({1, 1, 1});
  const AStarConfig config;
  EXPECT_EQ(FindPath(grid.View(), {1, 1, 1}, {3, 3, 3}, {}, config).status, SearchStatus::kStartBlocked);
  EXPECT_EQ(FindPath(grid.View(), {0, 0, -1}, {3, 3, 3}, {}, config).status, SearchStatus::kStartBlocked);
  EXPECT_EQ(FindPath(grid.View(), {0, 0, 0}, {1, 1, 1}, {}, config).status, SearchStatus::kGoalBlocked);
  EXPECT_EQ(FindPath(grid.View(), {0, 0, 0}, {4, 0, 0}, {}, config).status, SearchStatus::kGoalBlocked);

  const AStarResult same = FindPath(grid.View(), {2, 2, 2}, {2, 2, 2}, {}, config);
  ASSERT_EQ(same.status, SearchStatus::kFound);
  EXPECT_EQ(same.path, (std::vector<VoxelIndex>{VoxelIndex{2, 2, 2}}));
  EXPECT_EQ(same.cost, 0.0);
  EXPECT_EQ(same.expansions, 0);
}

TEST(AStarTest, TemporaryObstaclesAreAvoided) {
  const AStarConfig config;
  // A one-voxel corridor: a vehicle in the middle cuts it.
  const TestGrid corridor(5, 1, 1);
  const std::vector<VoxelIndex> middle = {{2, 0, 0}};
  EXPECT_EQ(FindPath(corridor.View(), {0, 0, 0}, {4, 0, 0}, middle, config).status, SearchStatus::kNoPath);
  EXPECT_EQ(FindPath(corridor.View(), {0, 0, 0}, {2, 0, 0}, middle, config).status, SearchStatus::kGoalBlocked);
  // The start is exempt: a vehicle can always plan out of a voxel another one claims.
  EXPECT_EQ(FindPath(corridor.View(), {2, 0, 0}, {4, 0, 0}, middle, config).status, SearchStatus::kFound);

  // In the open, (0,1,1) -> (4,1,1) around a vehicle at (2,1,1): 2 face and 2 edge steps.
  const TestGrid open(5, 3, 3);
  const AStarResult direct = FindPath(open.View(), {0, 1, 1}, {4, 1, 1}, {}, config);
  ASSERT_EQ(direct.status, SearchStatus::kFound);
  EXPECT_DOUBLE_EQ(direct.cost, 4.0);
  const std::vector<VoxelIndex> vehicle = {{2, 1, 1}, {2, 1, 1}};  // current and next voxel alike
  const AStarResult detour = FindPath(open.View(), {0, 1, 1}, {4, 1, 1}, vehicle, config);
  ASSERT_EQ(detour.status, SearchStatus::kFound);
  EXPECT_NEAR(detour.cost, 2 + 2 * kSqrt2, 1e-12);
  ExpectValidPath(detour.path, open, {0, 1, 1}, {4, 1, 1}, vehicle);
}

TEST(AStarTest, ResultsAreDeterministic) {
  const RandomCase c = MakeCase(17);
  const AStarResult a = FindPath(c.grid.View(), c.start, c.goal, c.temporary, AStarConfig{});
  std::vector<VoxelIndex> reversed(c.temporary.rbegin(), c.temporary.rend());
  const AStarResult b = FindPath(c.grid.View(), c.start, c.goal, reversed, AStarConfig{});
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.expansions, b.expansions);
}

TEST(AStarTest, ConfigValidation) {
  EXPECT_TRUE(AStarConfig{}.Validate().ok());
  EXPECT_TRUE(AStarConfig::Reference().Validate().ok());
  AStarConfig octile_reference = AStarConfig::Reference();
  octile_reference.heuristic = AStarHeuristic::kOctile;  // 10/14/17 keeps the octile heuristic consistent
  EXPECT_TRUE(octile_reference.Validate().ok());

  AStarConfig bad;
  bad.corner_step_cost = 3.0;  // > face + edge: the octile heuristic would overestimate
  EXPECT_FALSE(bad.Validate().ok());
  bad.heuristic = AStarHeuristic::kManhattan;  // no such promise: allowed
  EXPECT_TRUE(bad.Validate().ok());
  bad = AStarConfig{};
  bad.face_step_cost = 0.0;
  EXPECT_FALSE(bad.Validate().ok());
  bad = AStarConfig{};
  bad.max_expansions = 0;
  EXPECT_FALSE(bad.Validate().ok());
  EXPECT_NE(std::string(SearchStatusName(SearchStatus::kLimitReached)), "?");
}

// The collision-avoidance priority (search/priority.h) lives beside A*, which takes the obstacles it
// decides.
TEST(PriorityTest, ExplorersFirstThenNames) {
  const VehicleRank jurong{VehicleRole::kExplorer, "jurong"};
  const VehicleRank raffles{VehicleRole::kExplorer, "raffles"};
  const VehicleRank changi{VehicleRole::kPhotographer, "changi"};
  EXPECT_TRUE(HasPriority(jurong, raffles));
  EXPECT_FALSE(HasPriority(raffles, jurong));
  EXPECT_TRUE(HasPriority(raffles, changi));  // role before name: "changi" < "raffles" does not matter
  EXPECT_FALSE(HasPriority(changi, raffles));
}

TEST(PriorityTest, StrictTotalOrder) {
  const std::vector<VehicleRank> fleet = {
      {VehicleRole::kPhotographer, "sentosa"}, {VehicleRole::kExplorer, "raffles"},
      {VehicleRole::kPhotographer, "changi"},  {VehicleRole::kPhotographer, "nanyang"},
      {VehicleRole::kExplorer, "jurong"},      {VehicleRole::kPhotographer, "Changi"}};
  for (std::size_t a = 0; a < fleet.size(); ++a) {
    EXPECT_FALSE(HasPriority(fleet[a], fleet[a]));
    for (std::size_t b = 0; b < fleet.size(); ++b) {
      if (a == b) continue;
      // Exactly one of the two: antisymmetric and total.
      EXPECT_NE(HasPriority(fleet[a], fleet[b]), HasPriority(fleet[b], fleet[a])) << a << " " << b;
      for (std::size_t c = 0; c < fleet.size(); ++c) {
        if (HasPriority(fleet[a], fleet[b]) && HasPriority(fleet[b], fleet[c])) {
          EXPECT_TRUE(HasPriority(fleet[a], fleet[c])) << a << " " << b << " " << c;
        }
      }
    }
  }
  // The top of the order waits for nobody: here the explorer "jurong".
  const auto top = std::min_element(fleet.begin(), fleet.end(), HasPriority);
  EXPECT_EQ(top->name, "jurong");
}

}  // namespace
}  // namespace si::search
