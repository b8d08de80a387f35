// libFuzzer target: our scenario YAML (si::ParseScenarioYaml). The relative mesh and interest-point
// files resolve in a temporary folder holding the seed world's mesh.stl and points.pcd (the names the
// seed YAML uses), so that the whole file is read, not just up to the first mesh. Errors are expected;
// crashes, UB, leaks and hangs are findings.
#include "scenario/scenario_yaml.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/file.h"
#include "scenario/pcd.h"
#include "sim/test_worlds.h"  // the wall world the simulator tests use
#include "world/mesh_io.h"

namespace {

std::filesystem::path& Folder() {
  static std::filesystem::path folder;
  return folder;
}

void RemoveFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(Folder(), ignored);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Folder() = std::filesystem::temp_directory_path() / ("si-fuzz-scenario-" + std::to_string(getpid()));
  std::filesystem::create_directories(Folder());
  const si::ScenarioSpec spec = si::sim::testing::WallSpec();
  if (!si::WriteFileAtomic(Folder() / "mesh.stl", si::EncodeBinaryStl(spec.mesh)) ||
      !si::WriteFileAtomic(Folder() / "points.pcd", si::EncodeInterestPointsPcd(spec.interest_points))) {
    std::abort();
  }
  std::atexit(RemoveFolder);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)si::ParseScenarioYaml(text, Folder() / "scenario.yaml");
  return 0;
}
