#pragma once
// CARIC's worlds/<s>.world (SDF 1.7): every <model> other than ground_plane is part of the structure,
// placed by its <pose> (x y z roll pitch yaw) with the collision mesh <uri>file://<s>/<name>.stl</uri>
// (relative to models/) and its <scale>. The <state> block is ignored: <model> elements are authoritative.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "world/mesh.h"

namespace si {

struct CaricWorldModel {
  std::string name;
  std::string mesh_uri;                // as written, e.g. "file://mbs/mbs.stl"
  std::filesystem::path mesh_path;     // the uri without "file://", relative to models/
  Vec3 position_m = Vec3::Zero();
  Vec3 roll_pitch_yaw_rad = Vec3::Zero();
  Vec3 scale = Vec3::Ones();
};

Expected<std::vector<CaricWorldModel>> ParseCaricWorld(std::string_view xml, const std::string& source);

// Parses the world file and loads and places every model's mesh (files under `models_dir`), merged
// into one mesh. A mesh the world names but that is missing on disk is an error naming the file.
Expected<TriangleMesh> LoadCaricWorldMesh(const std::filesystem::path& world_file,
                                          const std::filesystem::path& models_dir);

}  // namespace si
