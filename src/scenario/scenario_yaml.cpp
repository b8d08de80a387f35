#include "scenario/scenario_yaml.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "core/file.h"
#include "scenario/builtin/builtin.h"
#include "scenario/pcd.h"
#include "core/strict_yaml.h"
#include "world/mesh_io.h"

namespace si {
namespace {

using Map = StrictYamlMap;

void ReadCamera(Map& m, CameraConfig& c) {
  c.hfov_deg = m.Number("hfov_deg", false, c.hfov_deg);
  c.vfov_deg = m.Number("vfov_deg", false, c.vfov_deg);
  c.mount_B_m = m.Vector("mount_B_m", false, c.mount_B_m);
  c.focal_length_m = m.Number("focal_length_m", false, c.focal_length_m);
  c.pixel_size_m = m.Number("pixel_size_m", false, c.pixel_size_m);
  c.exposure_s = m.Number("exposure_s", false, c.exposure_s);
  c.capture_period_s = m.Number("capture_period_s", false, c.capture_period_s);
}

void ReadGimbal(Map& m, GimbalConfig& g) {
  g.pitch_limit_deg = m.Number("pitch_limit_deg", false, g.pitch_limit_deg);
  g.yaw_limit_deg = m.Number("yaw_limit_deg", false, g.yaw_limit_deg);
  g.rate_limit_dps = m.Number("rate_limit_dps", false, g.rate_limit_dps);
  g.angle_mode_gain_per_s = m.Number("angle_mode_gain_per_s", false, g.angle_mode_gain_per_s);
  g.update_rate_hz = m.Number("update_rate_hz", false, g.update_rate_hz);
}

void ReadVehicleModel(Map& m, VehicleModel& v) {
  v.mass_kg = m.Number("mass_kg", false, v.mass_kg);
  v.body_radius_m = m.Number("body_radius_m", false, v.body_radius_m);
  v.body_half_height_m = m.Number("body_half_height_m", false, v.body_half_height_m);
  v.omega_xy = m.Number("omega_xy", false, v.omega_xy);
  v.omega_z = m.Number("omega_z", false, v.omega_z);
  v.zeta_xy = m.Number("zeta_xy", false, v.zeta_xy);
  v.zeta_z = m.Number("zeta_z", false, v.zeta_z);
  v.k_integral = m.Vector("k_integral", false, v.k_integral);
  v.max_tilt_deg = m.Number("max_tilt_deg", false, v.max_tilt_deg);
  v.antenna_offset_m = m.Number("antenna_offset_m", false, v.antenna_offset_m);
  v.has_lidar = m.Bool("has_lidar", v.has_lidar);
}

template <class Fn>
void ReadSection(Map& top, const std::string& key, Fn&& fn) {
  if (YAML::Node node = top.Optional(key)) {
    Map section(node, top.file(), key);
    fn(section);
    section.Finish();
  }
}

Mat3 ReadBoxRotation(Map& box) {
  const bool has_rotation = box.Has("rotation");
  const bool has_yaw = box.Has("yaw_deg");
  if (has_rotation && has_yaw)
    throw box.Fail(box.Required("rotation"), "give either 'rotation' or 'yaw_deg', not both");
  if (has_yaw) return RotationZ(DegToRad(box.Number("yaw_deg", true, 0.0)));
  if (!has_rotation) return Mat3::Identity();
  const YAML::Node node = box.Required("rotation");
  const auto r = box.Numbers(node, box.Join("rotation"), 9);
  Mat3 R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return R;
}

Role ReadRole(Map& vehicle) {
  const YAML::Node node = vehicle.Required("role");
  const std::string role = node.IsScalar() ? node.Scalar() : "";
  if (role == "explorer") return Role::kExplorer;
  if (role == "photographer") return Role::kPhotographer;
  throw vehicle.Fail(node,
                     "key '" + vehicle.Join("role") + "': expected 'explorer' or 'photographer', got '" + role + "'");
}

TriangleMesh ReadMeshes(Map& top, const std::filesystem::path& folder) {
  TriangleMesh merged;
  ForEachYamlItem(top, top.Required("meshes"), "meshes", [&](Map& item, std::size_t) {
    const std::filesystem::path file = folder / item.String("file", true, "");
    const Vec3 position = item.Vector("position_m", false, Vec3::Zero());
    const Vec3 rpy = item.Vector("rpy_deg", false, Vec3::Zero());
    const Vec3 scale = item.Vector("scale", false, Vec3::Ones());
    auto mesh = LoadMesh(file);
    if (!mesh) throw InputError(mesh.error().message);
    const Mat3 R = RotationFromYawPitchRoll(DegToRad(rpy.z()), DegToRad(rpy.y()), DegToRad(rpy.x()));
    merged.Append(mesh->Transformed(R, position, scale));
  });
  return merged;
}

ScenarioSpec ReadScenario(const YAML::Node& root, const std::filesystem::path& path) {
  const std::string file = path.string();
  Map top(root, file, "");

  const YAML::Node version = top.Required("format_version");
  if (top.ToNumber(version, "format_version") != kScenarioFormatVersion) {
    throw top.Fail(version, "format_version " + version.Scalar() + " is not supported (this build reads " +
                                std::to_string(kScenarioFormatVersion) + ")");
  }

  const std::filesystem::path folder = path.parent_path();
  ScenarioSpec spec;
  const bool generated = top.Has("generator");
  if (generated) {
    for (const char* key : {"meshes", "interest_points", "boxes"}) {
      if (top.Has(key))
        throw top.Fail(top.Required(key), std::string("key '") + key + "' cannot be used with 'generator'");
    }
    Map generator(top.Required("generator"), file, "generator");
    const std::string name = generator.String("name", true, "");
    BuiltinOptions options;
    options.point_spacing_m = generator.Number("point_spacing_m", false, options.point_spacing_m);
    generator.Finish();
    auto built = MakeBuiltinScenario(name, options);
    if (!built) throw InputError(file + ": generator: " + built.error().message);
    spec = std::move(*built);
    spec.name = top.String("name", false, spec.name);
  } else {
    spec.name = top.String("name", true, "");
    spec.mesh = ReadMeshes(top, folder);
    auto points = LoadInterestPointsPcd(folder / top.String("interest_points", true, ""));
    if (!points) throw InputError(points.error().message);
    spec.interest_points = std::move(*points);
    ForEachYamlItem(top, top.Required("boxes"), "boxes", [&](Map& item, std::size_t) {
      OrientedBox box;
      box.center_m = item.Vector("center_m", true, Vec3::Zero());
      box.size_m = item.Vector("size_m", true, Vec3::Ones());
      box.R_world_box = ReadBoxRotation(item);
      if (auto status = box.Validate(item.path()); !status)
        throw item.Fail(item.Required("size_m"), status.error().message);
      spec.boxes.push_back(box);
    });
  }

  spec.source = file;
  spec.gcs_position_m = top.Vector("gcs_m", !generated, spec.gcs_position_m);
  spec.time_limit_s = top.Number("time_limit_s", !generated, spec.time_limit_s);
  spec.r_des_mm_per_px = top.Number("r_des_mm_per_px", !generated, spec.r_des_mm_per_px);
  if (YAML::Node vehicles = generated ? top.Optional("vehicles") : top.Required("vehicles")) {
    spec.vehicles.clear();
    ForEachYamlItem(top, vehicles, "vehicles", [&](Map& item, std::size_t) {
      VehicleSpawn v;
      v.name = item.String("name", true, "");
      v.role = ReadRole(item);
      v.position_m = item.Vector("position_m", true, Vec3::Zero());
      v.yaw_rad = DegToRad(item.Number("yaw_deg", false, 0.0));
      spec.vehicles.push_back(v);
    });
  }
  ReadSection(top, "camera", [&](Map& m) { ReadCamera(m, spec.camera); });
  ReadSection(top, "gimbal", [&](Map& m) { ReadGimbal(m, spec.gimbal); });
  ReadSection(top, "explorer", [&](Map& m) { ReadVehicleModel(m, spec.explorer); });
  ReadSection(top, "photographer", [&](Map& m) { ReadVehicleModel(m, spec.photographer); });
  top.Finish();

  if (auto status = ValidateScenarioSpec(spec); !status) throw InputError(file + ": " + status.error().message);
  return spec;
}

std::string Vec(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

}  // namespace

Expected<ScenarioSpec> LoadScenarioYaml(const std::filesystem::path& path) {
  return Capture([&] { return ReadScenario(LoadYamlFile(path.string()), path); });
}

Expected<ScenarioSpec> ParseScenarioYaml(const std::string& text, const std::filesystem::path& path) {
  return Capture([&] { return ReadScenario(ParseYamlText(text, path.string()), path); });
}

std::string EncodeScenarioYaml(const ScenarioSpec& spec, const std::string& mesh_file,
                               const std::string& interest_points_file) {
  std::ostringstream out;
  out << "# swarm-inspect scenario (written by swarm-inspect scenario export)\n";
  out << "format_version: " << kScenarioFormatVersion << "\n";
  out << "name: " << spec.name << "\n";
  out << "meshes:\n  - file: " << mesh_file << "\n";
  out << "interest_points: " << interest_points_file << "\n";
  out << "boxes:\n";
  for (const auto& b : spec.boxes) {
    const Mat3& R = b.R_world_box;
    out << fmt::format("  - center_m: {}\n    size_m: {}\n    rotation: [{}, {}, {}, {}, {}, {}, {}, {}, {}]\n",
                       Vec(b.center_m), Vec(b.size_m), R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                       R(2, 1), R(2, 2));
  }
  out << "gcs_m: " << Vec(spec.gcs_position_m) << "\n";
  out << "vehicles:\n";
  for (const auto& v : spec.vehicles) {
    out << fmt::format("  - {{name: {}, role: {}, position_m: {}, yaw_deg: {}}}\n", v.name, RoleName(v.role),
                       Vec(v.position_m), RadToDeg(v.yaw_rad));
  }
  out << fmt::format("time_limit_s: {}\nr_des_mm_per_px: {}\n", spec.time_limit_s, spec.r_des_mm_per_px);
  const auto& c = spec.camera;
  out << fmt::format(
      "camera: {{hfov_deg: {}, vfov_deg: {}, mount_B_m: {}, focal_length_m: {}, pixel_size_m: {}, exposure_s: {}, "
      "capture_period_s: {}}}\n",
      c.hfov_deg, c.vfov_deg, Vec(c.mount_B_m), c.focal_length_m, c.pixel_size_m, c.exposure_s, c.capture_period_s);
  const auto& g = spec.gimbal;
  out << fmt::format(
      "gimbal: {{pitch_limit_deg: {}, yaw_limit_deg: {}, rate_limit_dps: {}, angle_mode_gain_per_s: {}, "
      "update_rate_hz: {}}}\n",
      g.pitch_limit_deg, g.yaw_limit_deg, g.rate_limit_dps, g.angle_mode_gain_per_s, g.update_rate_hz);
  for (const auto& [key, m] : {std::pair{"explorer", &spec.explorer}, std::pair{"photographer", &spec.photographer}}) {
    out << fmt::format(
        "{}: {{mass_kg: {}, body_radius_m: {}, body_half_height_m: {}, omega_xy: {}, omega_z: {}, zeta_xy: {}, "
        "zeta_z: {}, k_integral: {}, max_tilt_deg: {}, antenna_offset_m: {}, has_lidar: {}}}\n",
        key, m->mass_kg, m->body_radius_m, m->body_half_height_m, m->omega_xy, m->omega_z, m->zeta_xy, m->zeta_z,
        Vec(m->k_integral), m->max_tilt_deg, m->antenna_offset_m, m->has_lidar ? "true" : "false");
  }
  return out.str();
}

}  // namespace si
