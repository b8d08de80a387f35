// Determinism, pinned: a short `caric` mission on `towers` must give bit-identical result JSON (wall-time
// fields left out) and replay bytes on every run, with 1 or 2 worker threads, in every build type and
// on every machine with this toolchain. The hashes are FNV-1a 64 of those bytes.
//
// A change that alters behaviour on purpose changes them: check the change is intended, then update the
// two constants with the values this test prints.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/file.h"
#include "scenario/builtin/builtin.h"
#include "sim/mission.h"
#include "sim/replay.h"
#include "sim/result_json.h"
#include "strategies/registry.h"
#include "test_util.h"

namespace si {
namespace {

constexpr std::uint64_t kResultHash = 0x8dbf50225d3dbbfeull;
constexpr std::uint64_t kReplayHash = 0x489f58e178f32faeull;

std::uint64_t Fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string Hex(std::uint64_t v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "0x%016llxull", static_cast<unsigned long long>(v));
  return buffer;
}

TEST(CaricGolden, Towers1E1P120sHashesArePinned) {
  auto spec = MakeBuiltinScenario("towers");
  ASSERT_TRUE(spec.ok());
  auto scenario = Scenario::Build(*spec);
  ASSERT_TRUE(scenario.ok());
  auto factory = strategies::MakePlannerFactory("caric", std::nullopt);
  ASSERT_TRUE(factory.ok());
  testing::TempDir dir;
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    sim::MissionConfig config;
    config.strategy = "caric";
    config.fleet = sim::FleetSize{1, 1};
    config.time_limit_s = 120.0;
    config.threads = threads;
    const auto path = dir / ("golden" + std::to_string(threads) + ".replay");
    auto writer = sim::ReplayWriter::Open(path, "{}", **scenario);
    ASSERT_TRUE(writer.ok());
    auto result = sim::RunMission(**scenario, config, *factory, {}, writer->get());
    ASSERT_TRUE(result.ok()) << result.error().message;
    ASSERT_TRUE((*writer)->Close().ok());
    auto replay = ReadFile(path);
    ASSERT_TRUE(replay.ok());
    EXPECT_GT(result->score, 0.0);  // the mission did something worth pinning
    EXPECT_EQ(Hex(Fnv1a64(sim::ResultToJson(*result, "", false))), Hex(kResultHash));
    EXPECT_EQ(Hex(Fnv1a64(*replay)), Hex(kReplayHash));
  }
}

}  // namespace
}  // namespace si
