// Lidar-like ray batches on the `towers` built-in mesh (docs/caric-rules.md §5): one VLP-16
// scan is 16 beams over +-15 deg elevation x 440 azimuths = 7,040 rays of at most 50 m, cast from a
// sensor about 15 m from the facade at mid-height. The scan plane is tilted about the sensor's x axis
// as by the explorer's servo, so successive iterations sweep different parts of the building.
// Each benchmark runs on two meshes: argument 0 is `towers` as generated (86 large triangles), argument
// 1 the same surface with every triangle split 4 ways five times (88,064 triangles), the size of a real
// CARIC mesh (mbs: 67,956 triangles), so that BVH depth is representative.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "scenario/builtin/builtin.h"
#include "world/ray_caster.h"

namespace si {
namespace {

constexpr int kBeams = 16;
constexpr int kAzimuths = 440;
constexpr double kHalfFovDeg = 15.0;
constexpr double kMaxRange_m = 50.0;
constexpr double kStandOff_m = 15.0;
// Servo tilts sampled over its -90..+90 deg sweep: one scan per tilt.
constexpr int kTilts = 13;

const TriangleMesh& TowersMesh() {
  static const TriangleMesh mesh = [] {
    auto spec = MakeBuiltinScenario("towers");
    if (!spec) throw std::runtime_error(spec.error().message);
    return spec->mesh;
  }();
  return mesh;
}

// Splits every triangle into four at its edge midpoints, `levels` times.
TriangleMesh Subdivided(const TriangleMesh& mesh, int levels) {
  TriangleMesh out = mesh;
  for (int level = 0; level < levels; ++level) {
    TriangleMesh next;
    for (std::uint32_t t = 0; t < out.TriangleCount(); ++t) {
      const Vec3 a = out.Vertex(t, 0), b = out.Vertex(t, 1), c = out.Vertex(t, 2);
      const Vec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
      next.AddTriangle(a, ab, ca);
      next.AddTriangle(ab, b, bc);
      next.AddTriangle(ca, bc, c);
      next.AddTriangle(ab, bc, ca);
    }
    out = std::move(next);
  }
  return out;
}

constexpr int kDenseLevels = 5;

const RayCaster& Caster(std::int64_t dense = 0) {
  static const RayCaster coarse(TowersMesh());
  static const RayCaster fine(Subdivided(TowersMesh(), kDenseLevels));
  return dense != 0 ? fine : coarse;
}

// 15 m in front of the facade that a ray from far out along -y meets, at mid-height.
Vec3 SensorOrigin() {
  const Aabb bounds = TowersMesh().Bounds();
  const Vec3 center = 0.5 * (bounds.min_m + bounds.max_m);
  const Vec3 far(center.x(), bounds.min_m.y() - 100.0, center.z());
  const RayHit facade = Caster().FirstHit({.origin_m = far, .direction = Vec3::UnitY()});
  if (!facade.hit) throw std::runtime_error("towers: no facade in front of the sensor");
  return far + (facade.distance_m - kStandOff_m) * Vec3::UnitY();
}

// One scan per servo tilt: the VLP-16 pattern rotated about x by the tilt.
std::vector<std::vector<Ray>> LidarScans() {
  const Vec3 origin = SensorOrigin();
  std::vector<std::vector<Ray>> scans;
  for (int k = 0; k < kTilts; ++k) {
    const double tilt = DegToRad(-90.0 + 180.0 * k / (kTilts - 1));
    const Mat3 R = Eigen::AngleAxisd(tilt, Vec3::UnitX()).toRotationMatrix();
    std::vector<Ray>& scan = scans.emplace_back();
    for (int beam = 0; beam < kBeams; ++beam) {
      const double elevation = DegToRad(-kHalfFovDeg + 2.0 * kHalfFovDeg * beam / (kBeams - 1));
      for (int a = 0; a < kAzimuths; ++a) {
        const double azimuth = 2.0 * kPi * a / kAzimuths;
        const Vec3 d(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                     std::sin(elevation));
        scan.push_back({.origin_m = origin, .direction = R * d, .max_distance_m = kMaxRange_m});
      }
    }
  }
  return scans;
}

// Line-of-sight segments from the sensor: to each lidar return (checked with the scoring's 2.5 cm
// margin, so they are clear) or, for rays that miss, to the 50 m end of the beam.
std::vector<std::vector<Segment>> SightLines(const std::vector<std::vector<Ray>>& scans) {
  std::vector<std::vector<Segment>> lines;
  for (const auto& scan : scans) {
    std::vector<Segment>& out = lines.emplace_back();
    for (const Ray& ray : scan) {
      const RayHit hit = Caster().FirstHit(ray);
      const double reach = hit.hit ? hit.distance_m : kMaxRange_m;
      out.push_back({.from_m = ray.origin_m, .to_m = ray.origin_m + reach * ray.direction.normalized()});
    }
  }
  return lines;
}

void SetRate(benchmark::State& state, std::size_t rays_per_iteration) {
  const double rays = static_cast<double>(state.iterations()) * static_cast<double>(rays_per_iteration);
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
}

void BM_FirstHits(benchmark::State& state) {
  const auto scans = LidarScans();
  std::vector<RayHit> hits(scans.front().size());
  std::size_t k = 0;
  for (auto _ : state) {
    Caster(state.range(0)).FirstHits(scans[k++ % scans.size()], hits);
    benchmark::DoNotOptimize(hits.data());
  }
  SetRate(state, hits.size());
}

void BM_HitDistances(benchmark::State& state) {
  const auto scans = LidarScans();
  std::vector<double> distances(scans.front().size());
  std::size_t k = 0;
  for (auto _ : state) {
    Caster(state.range(0)).HitDistances(scans[k++ % scans.size()], distances);
    benchmark::DoNotOptimize(distances.data());
  }
  SetRate(state, distances.size());
}

void BM_FirstHitsParallel(benchmark::State& state) {
  const auto scans = LidarScans();
  std::vector<RayHit> hits(scans.front().size());
  std::size_t k = 0;
  for (auto _ : state) {
    Caster(state.range(0)).FirstHitsParallel(scans[k++ % scans.size()], hits);
    benchmark::DoNotOptimize(hits.data());
  }
  SetRate(state, hits.size());
}

void BM_Occluded(benchmark::State& state) {
  const auto lines = SightLines(LidarScans());
  std::vector<std::uint8_t> occluded(lines.front().size());
  std::size_t k = 0;
  for (auto _ : state) {
    Caster(state.range(0)).Occluded(lines[k++ % lines.size()], occluded, 0.025);
    benchmark::DoNotOptimize(occluded.data());
  }
  SetRate(state, occluded.size());
}

BENCHMARK(BM_FirstHits)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HitDistances)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FirstHitsParallel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Occluded)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace si

BENCHMARK_MAIN();
