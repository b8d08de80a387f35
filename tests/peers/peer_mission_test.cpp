// Whole short missions of the peer strategies on the built-in towers: they take off, fly, share their
// maps (racer-plus) and never throw; the same inputs give bit-identical results.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>

#include "scenario/builtin/builtin.h"
#include "scenario/single_box.h"
#include "sim/mission.h"
#include "sim/result_json.h"
#include "sim/test_worlds.h"
#include "strategies/registry.h"

namespace si {
namespace {

sim::MissionResult Fly(const std::string& strategy, sim::FleetSize fleet, double time_limit_s, bool single_box) {
  auto spec = MakeBuiltinScenario("towers");
  EXPECT_TRUE(spec.ok());
  auto scenario = Scenario::Build(*spec);
  EXPECT_TRUE(scenario.ok());
  if (single_box) scenario = WithSingleBox(**scenario);
  EXPECT_TRUE(scenario.ok());
  auto setup = strategies::MakeStrategy(strategy, std::nullopt);
  EXPECT_TRUE(setup.ok()) << setup.error().message;
  sim::MissionConfig config;
  config.strategy = strategy;
  config.fleet = fleet;
  config.time_limit_s = time_limit_s;
  config.threads = 1;
  if (setup->depth_camera) config.depth_camera = *setup->depth_camera;
  if (setup->comm) config.comm_mode = *setup->comm;
  auto result = sim::RunMission(**scenario, config, setup->factory);
  EXPECT_TRUE(result.ok()) << result.error().message;
  return *result;
}

TEST(SingleBoxTest, OneAxisAlignedBoxAroundAllTheBoxes) {
  auto spec = MakeBuiltinScenario("towers");
  ASSERT_TRUE(spec.ok());
  auto scenario = Scenario::Build(*spec);
  ASSERT_TRUE(scenario.ok());
  auto single = WithSingleBox(**scenario, 5.0);
  ASSERT_TRUE(single.ok()) << single.error().message;
  ASSERT_EQ((*single)->boxes().size(), 1u);
  const OrientedBox& box = (*single)->boxes().front();
  EXPECT_TRUE(box.R_world_box.isApprox(Mat3::Identity()));
  for (const auto& old : (*scenario)->boxes()) {
    for (const auto& c : old.Corners()) EXPECT_TRUE(box.Contains(c, 1e-9));
  }
  for (const auto& p : (*single)->interest_points()) EXPECT_TRUE(box.Contains(p.position_m));
}

TEST(PeerMissionTest, FrontierTakesOffExploresAndScores) {
  const auto r = Fly("frontier", sim::FleetSize{1, 0}, 60.0, true);
  ASSERT_EQ(r.vehicles.size(), 1u);
  EXPECT_TRUE(r.vehicles[0].planner_error.empty()) << r.vehicles[0].planner_error;
  EXPECT_GT(r.vehicles[0].distance_m, 20.0);
  EXPECT_EQ(r.vehicles_alive, 1u);
}

TEST(PeerMissionTest, RacerPlusSharesMapsAndCells) {
  const auto r = Fly("racer-plus", sim::FleetSize{1, 1}, 40.0, false);
  ASSERT_EQ(r.vehicles.size(), 2u);
  for (const auto& v : r.vehicles) {
    EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
    EXPECT_GT(v.comm_bytes_sent, 1000u) << v.name;
    EXPECT_GT(v.distance_m, 10.0) << v.name;
  }
  EXPECT_EQ(r.comm_mode, "unlimited");
}

// Records where its vehicle is at every tick.
class Track {
 public:
  void Record(const std::string& node, double t_s, const Vec3& p) {
    const std::lock_guard<std::mutex> lock(mutex_);
    at_[node][static_cast<long>(std::lround(t_s * 1000))] = p;
  }
  std::map<std::string, std::map<long, Vec3>> at_;

 private:
  std::mutex mutex_;
};

class TrackedPlanner final : public sim::Planner {
 public:
  TrackedPlanner(std::unique_ptr<sim::Planner> inner, std::string name, Track& track)
      : inner_(std::move(inner)), name_(std::move(name)), track_(track) {}
  [[nodiscard]] double TickPeriod_s() const override { return inner_->TickPeriod_s(); }
  sim::PlannerOutput Tick(const sim::Observation& obs) override {
    track_.Record(name_, obs.time_s, obs.state.position_m);
    return inner_->Tick(obs);
  }

 private:
  std::unique_ptr<sim::Planner> inner_;
  std::string name_;
  Track& track_;
};

// Every link cut the whole mission (the wall world: explorer jurong and photographer changi 3 m apart,
// both exploring the same wall): nobody hears anybody, so each keeps to its own altitude band (jurong,
// the first of the roster, the lower one, from 2 m up to 6.75 m; changi from 7.75 m up, once up there): the two never meet.
TEST(PeerMissionTest, DeafVehiclesKeepToTheirOwnAltitudeBands) {
  for (const std::string strategy : {"racer-plus", "frontier-plus", "frontier"}) {
    SCOPED_TRACE(strategy);
    auto scenario = Scenario::Build(sim::testing::WallSpec());
    ASSERT_TRUE(scenario.ok());
    auto setup = strategies::MakeStrategy(strategy, std::nullopt);
    ASSERT_TRUE(setup.ok());
    sim::MissionConfig config;
    config.strategy = strategy;
    config.time_limit_s = 90.0;
    config.threads = 1;
    for (const char* node : {"gcs", "jurong", "changi"}) config.faults.link_cuts.push_back({node, "", 0.0, 1e9});
    if (setup->depth_camera) config.depth_camera = *setup->depth_camera;
    if (setup->comm) config.comm_mode = *setup->comm;
    Track track;
    const auto factory = [inner = setup->factory, &track](
                             const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
      auto planner = inner(node);
      if (!planner) return planner.error();
      return std::unique_ptr<sim::Planner>(std::make_unique<TrackedPlanner>(std::move(*planner), node.name, track));
    };
    auto r = sim::RunMission(**scenario, config, factory);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->vehicles.size(), 2u);
    for (const auto& v : r->vehicles) {
      EXPECT_TRUE(v.alive) << v.name;
      EXPECT_GT(v.distance_m, 5.0) << v.name;
    }
    const auto& jurong = track.at_["jurong"];
    const auto& changi = track.at_["changi"];
    double closest = 1e9;
    double jurong_top = 0.0;
    for (const auto& [t, p] : jurong) {
      jurong_top = std::max(jurong_top, p.z());
      if (const auto it = changi.find(t); it != changi.end()) closest = std::min(closest, (p - it->second).norm());
    }
    EXPECT_GE(closest, 2.5);
    EXPECT_LT(jurong_top, 7.25);
    EXPECT_GT(changi.rbegin()->second.z(), jurong_top);  // changi ends above all jurong flew
  }
}

TEST(PeerMissionTest, FrontierPlusIsDeterministic) {
  const auto a = Fly("frontier-plus", sim::FleetSize{1, 0}, 30.0, true);
  const auto b = Fly("frontier-plus", sim::FleetSize{1, 0}, 30.0, true);
  EXPECT_EQ(sim::ResultToJson(a, "", false), sim::ResultToJson(b, "", false));
}

TEST(PeerMissionTest, PeersRequireTheirMissionSetup) {
  auto fuel = strategies::MakeStrategy("frontier", std::nullopt);
  ASSERT_TRUE(fuel.ok());
  ASSERT_TRUE(fuel->depth_camera.has_value());
  EXPECT_DOUBLE_EQ(fuel->depth_camera->max_range_m, 4.5);
  EXPECT_EQ(fuel->comm, sim::CommMode::kLineOfSight);
  auto plus = strategies::MakeStrategy("frontier-plus", std::nullopt);
  ASSERT_TRUE(plus.ok());
  EXPECT_DOUBLE_EQ(plus->depth_camera->max_range_m, 50.0);
  EXPECT_EQ(plus->comm, sim::CommMode::kUnlimited);
  auto caric = strategies::MakeStrategy("caric", std::nullopt);
  ASSERT_TRUE(caric.ok());
  EXPECT_FALSE(caric->depth_camera.has_value());
  // The depth camera is fixed to the body, as on FUEL's and RACER's drones.
  EXPECT_EQ(fuel->depth_camera->mount, sim::DepthMount::kBody);
  EXPECT_EQ(plus->depth_camera->mount, sim::DepthMount::kBody);
  // A peer's config file is read (a missing one is an error naming it).
  auto missing = strategies::MakeStrategy("frontier", std::filesystem::path("no-such-peer.yaml"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no-such-peer.yaml"), std::string::npos) << missing.error().message;
}

// The -surface rows differ only in the capture gimbal: the body-fixed depth camera sees the same, so
// the flight is the same to the bit, and the photographs differ.
TEST(PeerMissionTest, SurfaceGimbalFliesTheSameAndPhotographsDifferently) {
  const auto heading = Fly("frontier-plus", sim::FleetSize{1, 1}, 60.0, false);
  const auto surface = Fly("frontier-plus-surface", sim::FleetSize{1, 1}, 60.0, false);
  ASSERT_EQ(heading.vehicles.size(), surface.vehicles.size());
  for (std::size_t i = 0; i < heading.vehicles.size(); ++i) {
    const auto& a = heading.vehicles[i];
    const auto& b = surface.vehicles[i];
    EXPECT_EQ(a.distance_m, b.distance_m) << a.name;
    EXPECT_EQ(a.final_position_m, b.final_position_m) << a.name;
    EXPECT_EQ(a.min_structure_distance_m, b.min_structure_distance_m) << a.name;
    EXPECT_EQ(a.comm_bytes_sent, b.comm_bytes_sent) << a.name;
  }
  EXPECT_GT(heading.score, 0.0);
  EXPECT_NE(heading.score, surface.score);
}

}  // namespace
}  // namespace si
