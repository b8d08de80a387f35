#include "sim/replay.h"

#include <gtest/gtest.h>

#include "core/file.h"
#include "test_util.h"
#include "test_worlds.h"

namespace si::sim {
namespace {

ReplayFrame SampleFrame(double t) {
  ReplayFrame f;
  f.time_s = t;
  f.score = 2.5 * t;
  // The status is assigned, not aggregate-initialised from the literal: g++ 12 -O3 reports a bogus
  // -Warray-bounds on the literal's copy there.
  ReplayVehicle flying{Vec3(1, 2, 3), 0.5, 0.01, -0.02, 0.3, -0.4, true, {}};
  flying.status = std::string("inspect box 2 layer 5");
  f.vehicles.push_back(flying);
  // Too long and not ASCII: the writer keeps 48 bytes and replaces the others by '?'.
  f.vehicles.push_back({Vec3(4, 5, 0.1), 0, 0, 0, 0, 0, false, "caf\xc3\xa9 " + std::string(60, 'x')});
  f.detections.push_back({7, 0.75f});
  f.links.emplace_back(0, 2);
  f.lidar_points.emplace_back(9.5f, 1.0f, 2.0f);
  return f;
}

TEST(ReplayTest, WriteThenReadBack) {
  auto scenario = Scenario::Build(testing::WallSpec());
  ASSERT_TRUE(scenario.ok());
  si::testing::TempDir dir;
  const auto path = dir / "m.replay";
  auto writer = ReplayWriter::Open(path, "{\"fleet\":\"1E1P\"}", **scenario);
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  (*writer)->Write(SampleFrame(0.0));
  (*writer)->Write(SampleFrame(0.1));
  EXPECT_FALSE(std::filesystem::exists(path));  // only the temporary file until Close
  ASSERT_TRUE((*writer)->Close().ok());

  auto replay = LoadReplay(path);
  ASSERT_TRUE(replay.ok()) << replay.error().message;
  EXPECT_EQ(replay->version, kReplayVersion);
  EXPECT_EQ(replay->header_json, "{\"fleet\":\"1E1P\"}");
  EXPECT_EQ(replay->mesh, (*scenario)->mesh());
  EXPECT_EQ(replay->interest_points.size(), (*scenario)->interest_points().size());
  EXPECT_EQ(replay->boxes.size(), 1u);
  ASSERT_EQ(replay->frames.size(), 2u);
  const ReplayFrame& f = replay->frames[1];
  EXPECT_DOUBLE_EQ(f.time_s, 0.1);
  EXPECT_DOUBLE_EQ(f.score, 0.25);
  ASSERT_EQ(f.vehicles.size(), 2u);
  EXPECT_NEAR(f.vehicles[0].gimbal_yaw_rad, -0.4, 1e-7);
  EXPECT_FALSE(f.vehicles[1].alive);
  EXPECT_EQ(f.vehicles[0].status, "inspect box 2 layer 5");
  EXPECT_EQ(f.vehicles[1].status, "caf?? " + std::string(42, 'x'));
  EXPECT_EQ(f.detections[0].point, 7u);
  EXPECT_EQ(f.links[0], (std::pair<std::uint16_t, std::uint16_t>(0, 2)));
  EXPECT_EQ(f.lidar_points[0], Vec3f(9.5f, 1.0f, 2.0f));
}

TEST(ReplayTest, TruncatedOrForeignFilesAreErrors) {
  auto scenario = Scenario::Build(testing::WallSpec());
  si::testing::TempDir dir;
  const auto path = dir / "m.replay";
  auto writer = ReplayWriter::Open(path, "{}", **scenario);
  (*writer)->Write(SampleFrame(0.0));
  ASSERT_TRUE((*writer)->Close().ok());
  auto read = ReadFile(path);
  ASSERT_TRUE(read.ok());
  const std::string bytes = *read;

  // Every proper prefix is rejected with an offset, never a crash.
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{20}, bytes.size() / 2, bytes.size() - 1}) {
    auto parsed = ParseReplay(bytes.substr(0, cut), "cut.replay");
    ASSERT_FALSE(parsed.ok()) << cut;
    EXPECT_NE(parsed.error().message.find("cut.replay"), std::string::npos);
  }
  std::string foreign = bytes;
  foreign[0] = 'X';
  auto bad_magic = ParseReplay(foreign, "x.replay");
  ASSERT_FALSE(bad_magic.ok());
  EXPECT_NE(bad_magic.error().message.find("not a swarm-inspect replay"), std::string::npos);
  std::string future = bytes;
  future[8] = 9;
  auto bad_version = ParseReplay(future, "v.replay");
  ASSERT_FALSE(bad_version.ok());
  EXPECT_NE(bad_version.error().message.find("format version 9 is not supported"), std::string::npos);

  // A status byte outside printable ASCII, and a status length over the limit, name their offset.
  const std::size_t status_at = bytes.find("inspect box");
  ASSERT_NE(status_at, std::string::npos);
  std::string control = bytes;
  control[status_at + 3] = '\n';
  auto bad_byte = ParseReplay(control, "s.replay");
  ASSERT_FALSE(bad_byte.ok());
  EXPECT_NE(bad_byte.error().message.find("status byte " + std::to_string(status_at + 3) + " is not printable"),
            std::string::npos)
      << bad_byte.error().message;
  std::string long_status = bytes;
  long_status[status_at - 1] = static_cast<char>(49);
  auto bad_length = ParseReplay(long_status, "l.replay");
  ASSERT_FALSE(bad_length.ok());
  EXPECT_NE(bad_length.error().message.find("status length 49 is over 48"), std::string::npos);
}

TEST(ReplayTest, AbandonedWriterLeavesNoFile) {
  auto scenario = Scenario::Build(testing::WallSpec());
  si::testing::TempDir dir;
  {
    auto writer = ReplayWriter::Open(dir / "m.replay", "{}", **scenario);
    (*writer)->Write(SampleFrame(0.0));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "m.replay"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m.replay.tmp"));
}

}  // namespace
}  // namespace si::sim
