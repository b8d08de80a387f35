// Inserting lidar scans into the seed strategy's voxel maps: real VLP-16 scans (sim::Lidar, servo tilt
// swept over one period) from 12 m off the first `towers` tower at mid-height, into the global travel
// map alone and into a MapSet with the four box submaps. The `towers` scans return about 2,100 points
// (many beams see only sky); the bar is a full 7,040-point scan, so the scene also gets a
// closed 40 m room around the sensor (argument 1), where every beam returns. The explorer also carves
// each scan's free space into the submap of the box it works on (BM_CarveScanSubmap: the first box).

#include <benchmark/benchmark.h>

#include <stdexcept>

#include "map/map_update.h"
#include "scenario/load.h"
#include "sim/lidar.h"

namespace si {
namespace {

constexpr int kScans = 80;  // one servo period (8 s) at 10 Hz

struct Scans {
  std::vector<sim::LidarScan> scans;
  std::vector<OrientedBox> boxes;
  Vec3 position_m;
};

Scans MakeScans(bool closed_room) {
  auto scenario = LoadScenario("towers", std::nullopt);
  if (!scenario) throw std::runtime_error(scenario.error().message);
  TriangleMesh mesh = (*scenario)->mesh();
  const OrientedBox& first = (*scenario)->boxes().front();
  const Vec3 sensor = first.center_m - Vec3(0, first.size_m.y() / 2 + 12.0, 0);
  if (closed_room) mesh.AddAxisAlignedBox(sensor - Vec3::Constant(20.0), sensor + Vec3::Constant(20.0));
  const RayCaster caster(mesh);
  const sim::Lidar lidar;
  Scans out;
  out.boxes = (*scenario)->boxes();
  out.position_m = sensor;
  for (int k = 0; k < kScans; ++k) {
    sim::LidarScan scan;
    lidar.Scan(caster, Mat3::Identity(), out.position_m, 0.1 * k, scan);
    out.scans.push_back(std::move(scan));
  }
  return out;
}

const Scans& TowersScans(std::int64_t closed_room) {
  static const Scans open = MakeScans(false);
  static const Scans room = MakeScans(true);
  return closed_room != 0 ? room : open;
}

double MeanPoints(const Scans& s) {
  std::size_t n = 0;
  for (const auto& scan : s.scans) n += scan.points_W_m.size();
  return static_cast<double>(n) / static_cast<double>(s.scans.size());
}

void BM_InsertScanGlobal(benchmark::State& state) {
  const Scans& s = TowersScans(state.range(0));
  map::VoxelMap global = map::VoxelMap::Global(map::VoxelMapConfig{});
  std::vector<map::VoxelIndex> changed;
  std::size_t k = 0;
  for (auto _ : state) {
    changed.clear();
    global.InsertScan(s.scans[k++ % s.scans.size()].points_W_m, s.position_m, {}, &changed);
    benchmark::DoNotOptimize(changed.data());
  }
  state.counters["points_per_scan"] = MeanPoints(s);
}

void BM_InsertScanMapSet(benchmark::State& state) {
  const Scans& s = TowersScans(state.range(0));
  map::MapSet maps(map::VoxelMapConfig{});
  for (const auto& box : s.boxes) maps.AddSubmap(box, false);
  std::vector<map::MapVoxel> changed;
  std::size_t k = 0;
  for (auto _ : state) {
    changed.clear();
    maps.InsertScan(s.scans[k++ % s.scans.size()].points_W_m, s.position_m, {}, &changed);
    benchmark::DoNotOptimize(changed.data());
  }
  state.counters["points_per_scan"] = MeanPoints(s);
}

void BM_CarveScanSubmap(benchmark::State& state) {
  const Scans& s = TowersScans(state.range(0));
  map::MapSet maps(map::VoxelMapConfig{});
  for (const auto& box : s.boxes) maps.AddSubmap(box, false);
  std::vector<map::MapVoxel> seen;
  std::size_t k = 0;
  for (auto _ : state) {
    seen.clear();
    const sim::LidarScan& scan = s.scans[k++ % s.scans.size()];
    maps.CarveScan(scan.points_W_m, scan.origin_W_m, 1, &seen);
    benchmark::DoNotOptimize(seen.data());
  }
  state.counters["points_per_scan"] = MeanPoints(s);
}

BENCHMARK(BM_InsertScanGlobal)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InsertScanMapSet)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CarveScanSubmap)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace si

BENCHMARK_MAIN();
