// Map sharing between FrontierExplorers: a vehicle sends its own new voxels only to peers it has heard
// from recently (the simulator delivers only over the links of the mission's comm model), and the
// receiver's map then knows them.

#include <gtest/gtest.h>

#include <limits>

#include "peers/frontier_explorer.h"

namespace si::peers {
namespace {

sim::Observation At(double t, const Vec3& p, const std::vector<OrientedBox>* boxes) {
  sim::Observation obs;
  obs.time_s = t;
  obs.state.position_m = p;
  obs.boxes = boxes;
  return obs;
}

sim::DepthImage ForwardRay(const Vec3& origin) {
  sim::DepthImage image;
  image.origin_W_m = origin;
  image.width_px = 1;
  image.height_px = 1;
  image.hfov_deg = 10.0;
  image.vfov_deg = 10.0;
  image.max_range_m = 4.2;
  image.depth_m = {std::numeric_limits<float>::infinity()};  // no return: free up to 4.2 m along +x
  return image;
}

TEST(SharingTest, OwnVoxelsGoOnlyToPeersHeardFromAndReachTheirMaps) {
  OrientedBox box;
  box.center_m = Vec3(0.5, 0.5, 10.5);
  box.size_m = Vec3(20, 20, 10);
  const std::vector<OrientedBox> boxes = {box};
  FrontierExplorer a(FuelConfig(), "a");
  FrontierExplorer b(FuelConfig(), "b");

  // a hears b (a position report), sees along +x and shares at t = 0.
  sim::Observation obs = At(0.0, Vec3(0, 0, 10), &boxes);
  sim::Message hello;
  hello.from = "b";
  hello.payload = msg::PositionReport{Vec3(3, 3, 10), Vec3::Zero(), 0.0};
  obs.inbox = {hello};
  obs.depth_images = {ForwardRay(Vec3(0, 0, 10))};
  std::vector<sim::Message> outbox;
  a.Sense(obs, outbox);
  ASSERT_NE(a.map(), nullptr);
  const std::size_t carved = a.map()->log().size();
  EXPECT_EQ(carved, 5u);  // voxels centred at x = 0..4 (a voxel's centre sits on a whole metre)

  const msg::FrontierMapDelta* delta = nullptr;
  int to_b = 0;
  for (const auto& m : outbox) {
    EXPECT_TRUE(m.to == "b" || m.to == sim::kBroadcast) << m.to;
    if (m.to == "b") {
      ++to_b;
      delta = m.payload.As<msg::FrontierMapDelta>();
    }
  }
  ASSERT_EQ(to_b, 1);
  ASSERT_NE(delta, nullptr);
  EXPECT_EQ(delta->free_voxels.size(), carved);
  EXPECT_TRUE(delta->occupied_voxels.empty());
  EXPECT_EQ(sim::EncodedSize(sim::Message{"a", "b", *delta}), 2u + 1 + 2 + 1 + 1 + 4 + 4 + carved * 6);

  // b receives it: its map knows the same voxels, and it does not echo them back as its own.
  sim::Observation obs_b = At(0.1, Vec3(3, 3, 10), &boxes);
  sim::Message m{"a", "b", *delta};
  obs_b.inbox = {m};
  std::vector<sim::Message> outbox_b;
  b.Sense(obs_b, outbox_b);
  for (int x = 0; x <= 4; ++x) {
    const VoxelIndex v = b.map()->IndexOf(Vec3(x, 0, 10));
    EXPECT_EQ(b.map()->At(v), VoxelState::kFree) << x;
  }
  for (const auto& out : outbox_b) EXPECT_EQ(out.payload.As<msg::FrontierMapDelta>(), nullptr);

  // Nothing new and b not heard from for long: a sends b nothing more.
  std::vector<sim::Message> later;
  a.Sense(At(10.0, Vec3(0, 0, 10), &boxes), later);
  for (const auto& out : later) EXPECT_EQ(out.payload.As<msg::FrontierMapDelta>(), nullptr);
}

TEST(SharingTest, BoxesTooLargeForTheGridAreAnErrorNotACrash) {
  OrientedBox box;
  box.size_m = Vec3(40000, 10, 10);  // more than 32767 voxels along x
  const std::vector<OrientedBox> boxes = {box};
  FrontierPlanner planner(FuelConfig(), "a");
  EXPECT_THROW(planner.Tick(At(0.0, Vec3::Zero(), &boxes)), std::runtime_error);
  EXPECT_EQ(FrontierMap::GridDims(boxes, FrontierMapConfig{}).x, 40031);
}

}  // namespace
}  // namespace si::peers
