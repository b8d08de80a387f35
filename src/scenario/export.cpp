#include "scenario/export.h"

#include "core/file.h"
#include "scenario/pcd.h"
#include "scenario/scenario_yaml.h"
#include "world/mesh_io.h"

namespace si {

Expected<ExportedFiles> ExportScenario(const ScenarioSpec& spec, const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return Error{folder.string() + ": cannot create the folder: " + ec.message()};
  const std::string mesh_name = spec.name + ".stl";
  const std::string points_name = spec.name + "_interest_points.pcd";
  ExportedFiles files{folder / (spec.name + ".yaml"), folder / mesh_name, folder / points_name};
  if (auto s = SaveBinaryStl(spec.mesh, files.mesh); !s) return s.error();
  if (auto s = WriteFileAtomic(files.interest_points, EncodeInterestPointsPcd(spec.interest_points)); !s)
    return s.error();
  if (auto s = WriteFileAtomic(files.yaml, EncodeScenarioYaml(spec, mesh_name, points_name)); !s) return s.error();
  return files;
}

}  // namespace si
