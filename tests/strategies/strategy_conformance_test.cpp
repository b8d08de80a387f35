// What every strategy of the table must do, checked the day it is registered (issue 13): short
// missions on the tiny wall world (tests/sim/test_worlds.h, one explorer and one photographer) with the
// strategy's own mission setup (depth camera, comm model).
//   - the factory makes a planner for every role; a mission runs with no planner error and no rejected
//     setpoint, and twice gives the same result to the byte;
//   - a killed vehicle's planner is never ticked again;
//   - with every link cut for the whole mission (nobody hears anything), every survivor still ends home
//     or holding still.

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <mutex>

#include "sim/mission.h"
#include "sim/result_json.h"
#include "sim/test_worlds.h"
#include "strategies/registry.h"

namespace si::strategies {
namespace {

// Records the simulated time of each tick of the planner it wraps.
class TickLog {
 public:
  void Record(const std::string& node, double t_s) {
    const std::lock_guard<std::mutex> lock(mutex_);
    last_tick_s_[node] = t_s;
  }
  [[nodiscard]] double LastTick(const std::string& node) const { return last_tick_s_.at(node); }

 private:
  std::mutex mutex_;
  std::map<std::string, double> last_tick_s_;
};

class LoggedPlanner final : public sim::Planner {
 public:
  LoggedPlanner(std::unique_ptr<sim::Planner> inner, std::string name, TickLog& log)
      : inner_(std::move(inner)), name_(std::move(name)), log_(log) {}
  [[nodiscard]] double TickPeriod_s() const override { return inner_->TickPeriod_s(); }
  sim::PlannerOutput Tick(const sim::Observation& obs) override {
    log_.Record(name_, obs.time_s);
    return inner_->Tick(obs);
  }

 private:
  std::unique_ptr<sim::Planner> inner_;
  std::string name_;
  TickLog& log_;
};

struct Flight {
  sim::MissionResult result;
  std::string json;
};

// The wall world moved by `offset_m` and turned by `yaw_rad` about the origin: the same site anywhere.
ScenarioSpec Moved(ScenarioSpec spec, const Vec3& offset_m, double yaw_rad) {
  const Mat3 R = Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix();
  const auto move = [&](const Vec3& p) -> Vec3 { return R * p + offset_m; };
  for (Vec3f& v : spec.mesh.vertices_m) v = move(v.cast<double>()).cast<float>();
  for (OrientedBox& b : spec.boxes) {
    b.center_m = move(b.center_m);
    b.R_world_box = R * b.R_world_box;
  }
  for (InterestPoint& p : spec.interest_points) {
    p.position_m = move(p.position_m);
    p.normal_W = R * p.normal_W;
  }
  spec.gcs_position_m = move(spec.gcs_position_m);
  for (VehicleSpawn& v : spec.vehicles) {
    v.position_m = move(v.position_m);
    v.yaw_rad += yaw_rad;
  }
  return spec;
}

Flight Fly(const std::string& strategy, double time_limit_s, const sim::FaultSchedule& faults, TickLog* log,
           const ScenarioSpec& spec = sim::testing::WallSpec()) {
  auto scenario = Scenario::Build(spec);
  auto setup = MakeStrategy(strategy, std::nullopt);
  if (!scenario.ok() || !setup.ok()) {
    ADD_FAILURE() << "no scenario or no strategy '" << strategy << "'";
    return {};
  }
  sim::MissionConfig config;
  config.strategy = strategy;
  config.time_limit_s = time_limit_s;
  config.threads = 1;
  config.faults = faults;
  if (setup->depth_camera) config.depth_camera = *setup->depth_camera;
  if (setup->comm) config.comm_mode = *setup->comm;
  sim::PlannerFactory factory = setup->factory;
  if (log != nullptr) {
    factory = [inner = setup->factory, log](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
      auto planner = inner(node);
      if (!planner) return planner.error();
      return std::unique_ptr<sim::Planner>(std::make_unique<LoggedPlanner>(std::move(*planner), node.name, *log));
    };
  }
  auto result = sim::RunMission(**scenario, config, factory);
  if (!result.ok()) {
    ADD_FAILURE() << result.error().message;
    return {};
  }
  return {*result, sim::ResultToJson(*result, "", false)};
}

class StrategyConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(StrategyConformance, FliesCleanlyAndTheSameTwice) {
  const Flight a = Fly(GetParam(), 60.0, {}, nullptr);
  ASSERT_EQ(a.result.vehicles.size(), 2u);
  for (const auto& v : a.result.vehicles) {
    EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
    EXPECT_EQ(v.rejected_setpoints, 0u) << v.name;
  }
  EXPECT_GT(a.result.profile.planner_ticks, 0u);
  const Flight b = Fly(GetParam(), 60.0, {}, nullptr);
  EXPECT_EQ(a.json, b.json);
}

TEST_P(StrategyConformance, AKilledVehiclesPlannerIsNeverTickedAgain) {
  sim::FaultSchedule faults;
  faults.kills.push_back({"changi", 10.0});
  TickLog log;
  const Flight f = Fly(GetParam(), 40.0, faults, &log);
  ASSERT_EQ(f.result.vehicles.size(), 2u);
  EXPECT_FALSE(f.result.vehicles[1].alive);
  EXPECT_TRUE(f.result.vehicles[1].killed_by_fault);
  // Kill times are mission time; ticks are simulated time, which runs ahead by the wait for take-off.
  const double start_s = f.result.mission_start_s;
  EXPECT_LE(log.LastTick("changi"), start_s + 10.0 + 1e-9);
  EXPECT_GT(log.LastTick("jurong"), start_s + 30.0);  // the others go on
}

TEST_P(StrategyConformance, HearingNothingItStillEndsHomeOrHoldingStill) {
  sim::FaultSchedule faults;
  for (const char* node : {"gcs", "jurong", "changi"}) faults.link_cuts.push_back({node, "", 0.0, 1e9});
  const Flight f = Fly(GetParam(), 90.0, faults, nullptr);
  ASSERT_EQ(f.result.vehicles.size(), 2u);
  for (const auto& v : f.result.vehicles) {
    EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
    EXPECT_TRUE(v.alive) << v.name;  // nothing here kills a vehicle but a collision
    if (v.alive) {
      EXPECT_TRUE(v.ended_home || v.ended_still) << v.name << " ends at " << v.final_speed_mps << " m/s";
    }
  }
}

// Issue 25: a site far from the origin (CARIC's reference map spans ±200 m around it), in float mesh
// coordinates 7 km out: every strategy flies it as it flies the wall at home, with no planner error, no
// collision, and each vehicle going out from its spawn if it does so at home. Turned as well, the site
// is flown with no planner error and no collision (a world-aligned lattice, as cyclops's, then cuts it
// otherwise, so the flight may differ).
TEST_P(StrategyConformance, FliesASiteSevenKilometresOutAsAtHome) {
  const Flight home = Fly(GetParam(), 60.0, {}, nullptr);
  const Flight far = Fly(GetParam(), 60.0, {}, nullptr, Moved(sim::testing::WallSpec(), Vec3(7300, -4100, 0), 0.0));
  const Flight turned = Fly(GetParam(), 60.0, {}, nullptr, Moved(sim::testing::WallSpec(), Vec3(-2900, 8800, 0), 2.3));
  ASSERT_EQ(home.result.vehicles.size(), 2u);
  for (const Flight* f : {&far, &turned}) {
    ASSERT_EQ(f->result.vehicles.size(), 2u);
    EXPECT_TRUE(f->result.planner_errors.empty())
        << f->result.planner_errors.front().node << ": " << f->result.planner_errors.front().what;
    EXPECT_TRUE(f->result.collisions.empty());
  }
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(far.result.vehicles[i].never_left_spawn(), home.result.vehicles[i].never_left_spawn())
        << far.result.vehicles[i].name << " went " << far.result.vehicles[i].max_departure_m << " m out, at home "
        << home.result.vehicles[i].max_departure_m << " m";
  }
}

std::string Name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s) c = (c == '-') ? '_' : c;
  return s;
}

INSTANTIATE_TEST_SUITE_P(EveryStrategy, StrategyConformance, ::testing::ValuesIn(StrategyNames()), Name);

}  // namespace
}  // namespace si::strategies
