// Writes the generated part of the seed corpora: `make_seeds OUT` fills OUT/<target>/ with valid
// inputs made by our own encoders (binary STL, PCD, scenario YAML, replay). The hand-written text seeds
// live in fuzz/seeds/<target>/ and are copied next to these by scripts/fuzz.sh.
#include <filesystem>
#include <iostream>
#include <string>

#include "core/file.h"
#include "scenario/pcd.h"
#include "scenario/scenario_yaml.h"
#include "sim/replay.h"
#include "sim/test_worlds.h"  // the wall world the simulator tests use
#include "world/mesh_io.h"

namespace {

using si::Status;

Status Write(const std::filesystem::path& out, const std::string& target, const std::string& name,
             const std::string& bytes) {
  std::filesystem::create_directories(out / target);
  return si::WriteFileAtomic(out / target / name, bytes);
}

si::sim::ReplayFrame Frame(double t) {
  si::sim::ReplayFrame f;
  f.time_s = t;
  f.score = 2.5 * t;
  f.vehicles.push_back({si::Vec3(1, 2, 3), 0.5, 0.01, -0.02, 0.3, -0.4, true, "inspect box 1/2 to (3, 4, 5)"});
  f.vehicles.push_back({si::Vec3(4, 5, 0.1), 0, 0, 0, 0, 0, false, ""});
  f.detections.push_back({7, 0.75f});
  f.links.emplace_back(0, 2);
  f.lidar_points.emplace_back(9.5f, 1.0f, 2.0f);
  return f;
}

int Run(const std::filesystem::path& out) {
  const si::ScenarioSpec spec = si::sim::testing::WallSpec();
  si::TriangleMesh small;  // a second, tiny STL seed: one triangle
  small.AddTriangle(si::Vec3(0, 0, 0), si::Vec3(1, 0, 0), si::Vec3(0, 1, 0));
  std::vector<si::InterestPoint> few(spec.interest_points.begin(), spec.interest_points.begin() + 3);
  for (const Status& s : {
           Write(out, "stl", "wall.stl", si::EncodeBinaryStl(spec.mesh)),
           Write(out, "stl", "triangle.stl", si::EncodeBinaryStl(small)),
           Write(out, "pcd", "wall.pcd", si::EncodeInterestPointsPcd(spec.interest_points)),
           Write(out, "pcd", "three.pcd", si::EncodeInterestPointsPcd(few)),
           Write(out, "scenario_yaml", "wall.yaml", si::EncodeScenarioYaml(spec, "mesh.stl", "points.pcd")),
       }) {
    if (!s) {
      std::cerr << "make_seeds: " << s.error().message << "\n";
      return 1;
    }
  }

  auto scenario = si::Scenario::Build(spec);
  if (!scenario) {
    std::cerr << "make_seeds: " << scenario.error().message << "\n";
    return 1;
  }
  std::filesystem::create_directories(out / "replay");
  auto writer = si::sim::ReplayWriter::Open(out / "replay" / "wall.replay", "{\"fleet\":\"1E1P\"}", **scenario);
  if (!writer) {
    std::cerr << "make_seeds: " << writer.error().message << "\n";
    return 1;
  }
  (*writer)->Write(Frame(0.0));
  (*writer)->Write(Frame(0.1));
  if (auto closed = (*writer)->Close(); !closed) {
    std::cerr << "make_seeds: " << closed.error().message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_seeds OUT_DIR\n";
    return 2;
  }
  return Run(argv[1]);
}
