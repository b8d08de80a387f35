#include "scenario/caric/world_file.h"

#include <tinyxml2.h>

#include <cmath>
#include <system_error>

#include "core/file.h"
#include "core/parse.h"
#include "world/mesh_io.h"

namespace si {
namespace {

using tinyxml2::XMLElement;

// An SDF pose: p_parent = R * p_child + t.
struct Pose {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 roll_pitch_yaw_rad = Vec3::Zero();  // as written
  bool identity = true;
};

// a * b: the pose of b's child frame in a's parent frame (angles not kept).
Pose Compose(const Pose& a, const Pose& b) {
  Pose out;
  out.R = a.R * b.R;
  out.t = a.R * b.t + a.t;
  out.identity = false;
  return out;
}

// Roll, pitch, yaw with R = Rz(yaw) * Ry(pitch) * Rx(roll); at pitch = +-90 degrees roll is taken as 0.
Vec3 RollPitchYawOf(const Mat3& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::hypot(R(0, 0), R(1, 0)) < 1e-9) return Vec3(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  return Vec3(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

// The scheme prefixes a mesh URI may have; both name a path relative to models/ (CARIC puts models/ on
// Gazebo's model path).
constexpr std::string_view kUriSchemes[] = {"file://", "model://"};

// Stock Gazebo models a world may include; they are not part of the structure.
constexpr std::string_view kStockIncludes[] = {"model://sun", "model://ground_plane"};

class WorldParser {
 public:
  WorldParser(std::string_view xml, const std::string& source) : xml_(xml), source_(source) {}

  std::vector<CaricWorldModel> Parse() const {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml_.data(), xml_.size()) != tinyxml2::XML_SUCCESS) {
      Fail(doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr());
    }
    const XMLElement* sdf = doc.RootElement();
    if (sdf == nullptr || std::string_view(sdf->Name()) != "sdf") {
      Fail(sdf == nullptr ? 1 : sdf->GetLineNum(), "expected an <sdf> root element");
    }
    const XMLElement* world = sdf->FirstChildElement("world");
    if (world == nullptr) Fail(sdf->GetLineNum(), "<sdf> has no <world>");
    if (const XMLElement* second = world->NextSiblingElement("world")) {
      Fail(second->GetLineNum(), "a second <world>: one is expected");
    }
    std::vector<CaricWorldModel> models;
    // Only the <world>'s own children: the <state> block repeats model poses, and <model> is authoritative.
    for (const XMLElement* e = world->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string_view name = e->Name();
      if (name == "include") CheckInclude(e);
      if (name != "model") continue;
      const char* model_name = e->Attribute("name");
      if (model_name == nullptr || *model_name == '\0') Fail(e->GetLineNum(), "a <model> has no name");
      if (std::string_view(model_name) == "ground_plane") continue;
      models.push_back(ParseModel(e, model_name));
    }
    if (models.empty()) Fail(world->GetLineNum(), "the world has no structure model (only ground_plane or none)");
    return models;
  }

 private:
  [[noreturn]] void Fail(int line, const std::string& what) const {
    throw InputError(source_ + ": line " + std::to_string(line) + ": " + what);
  }

  static std::string TextOf(const XMLElement* e) { return e->GetText() == nullptr ? std::string() : e->GetText(); }

  void CheckInclude(const XMLElement* include) const {
    const XMLElement* uri = include->FirstChildElement("uri");
    const std::string text(Trim(uri == nullptr ? std::string() : TextOf(uri)));
    for (auto stock : kStockIncludes) {
      if (text == stock) return;
    }
    Fail(include->GetLineNum(), "<include> of '" + text +
                                    "': only model://sun and model://ground_plane can be included; the structure must "
                                    "be a <model> with a collision mesh");
  }

  // The element's <pose> child ("x y z roll pitch yaw", metres and radians); none is the zero pose.
  Pose PoseOf(const XMLElement* parent, const std::string& what) const {
    Pose pose;
    const XMLElement* e = parent->FirstChildElement("pose");
    if (e == nullptr) return pose;
    for (const char* frame : {"frame", "relative_to"}) {
      const char* value = e->Attribute(frame);
      if (value != nullptr && *value != '\0') {
        Fail(e->GetLineNum(),
             what + ": <pose " + frame + "=\"" + value + "\">: only poses relative to the parent are supported");
      }
    }
    const std::string text = TextOf(e);
    const auto v = ParseNumberList(text);
    if (!v || v->size() != 6) {
      Fail(e->GetLineNum(), what + ": <pose> is '" + text + "', expected 6 numbers: x y z roll pitch yaw");
    }
    const auto& n = *v;
    pose.t = Vec3(n[0], n[1], n[2]);
    pose.roll_pitch_yaw_rad = Vec3(n[3], n[4], n[5]);
    pose.R = RotationFromYawPitchRoll(n[5], n[4], n[3]);
    pose.identity = pose.t.isZero(0.0) && pose.roll_pitch_yaw_rad.isZero(0.0);
    return pose;
  }

  CaricWorldModel ParseModel(const XMLElement* model, const std::string& name) const {
    const std::string what = "model '" + name + "'";
    if (const XMLElement* nested = model->FirstChildElement("model")) {
      Fail(nested->GetLineNum(), what + ": nested models are not supported");
    }
    const Pose model_pose = PoseOf(model, what);
    CaricWorldModel out;
    out.name = name;
    int meshes = 0;
    for (const XMLElement* link = model->FirstChildElement("link"); link != nullptr;
         link = link->NextSiblingElement("link")) {
      const Pose link_pose = PoseOf(link, what + " link");
      for (const XMLElement* collision = link->FirstChildElement("collision"); collision != nullptr;
           collision = collision->NextSiblingElement("collision")) {
        const XMLElement* geometry = collision->FirstChildElement("geometry");
        const XMLElement* shape = geometry == nullptr ? nullptr : geometry->FirstChildElement();
        if (shape == nullptr) Fail(collision->GetLineNum(), what + ": a <collision> has no <geometry>");
        if (std::string_view(shape->Name()) != "mesh") {
          Fail(shape->GetLineNum(),
               what + ": collision geometry <" + shape->Name() + "> is not supported, expected <mesh>");
        }
        if (++meshes > 1) Fail(collision->GetLineNum(), what + ": a second collision mesh; one a model is supported");
        ReadMesh(shape, what, out);
        const Pose collision_pose = PoseOf(collision, what + " collision");
        if (link_pose.identity && collision_pose.identity) {
          // The usual case: the model pose, its angles kept as written.
          out.position_m = model_pose.t;
          out.roll_pitch_yaw_rad = model_pose.roll_pitch_yaw_rad;
        } else {
          const Pose pose = Compose(Compose(model_pose, link_pose), collision_pose);
          out.position_m = pose.t;
          out.roll_pitch_yaw_rad = RollPitchYawOf(pose.R);
        }
      }
    }
    if (meshes == 0) Fail(model->GetLineNum(), what + " has no collision mesh (<link><collision><geometry><mesh>)");
    return out;
  }

  void ReadMesh(const XMLElement* mesh, const std::string& what, CaricWorldModel& out) const {
    const XMLElement* uri = mesh->FirstChildElement("uri");
    out.mesh_uri = uri == nullptr ? std::string() : std::string(Trim(TextOf(uri)));
    if (out.mesh_uri.empty()) Fail(mesh->GetLineNum(), what + ": the collision <mesh> has no <uri>");
    bool known_scheme = false;
    for (auto scheme : kUriSchemes) {
      if (out.mesh_uri.starts_with(scheme)) {
        out.mesh_path = out.mesh_uri.substr(scheme.size());
        known_scheme = true;
      }
    }
    if (!known_scheme || out.mesh_path.empty()) {
      Fail(uri->GetLineNum(), what + ": mesh uri '" + out.mesh_uri + "', expected file://<path relative to models/>");
    }
    if (const XMLElement* scale = mesh->FirstChildElement("scale")) {
      const std::string text = TextOf(scale);
      const auto v = ParseNumberList(text);
      if (!v || v->size() != 3 || (*v)[0] <= 0.0 || (*v)[1] <= 0.0 || (*v)[2] <= 0.0) {
        Fail(scale->GetLineNum(), what + ": mesh <scale> is '" + text + "', expected 3 numbers > 0");
      }
      out.scale = Vec3((*v)[0], (*v)[1], (*v)[2]);
    }
  }

  std::string_view xml_;
  const std::string& source_;
};

}  // namespace

Expected<std::vector<CaricWorldModel>> ParseCaricWorld(std::string_view xml, const std::string& source) {
  return Capture([&] { return WorldParser(xml, source).Parse(); });
}

Expected<TriangleMesh> LoadCaricWorldMesh(const std::filesystem::path& world_file,
                                          const std::filesystem::path& models_dir) {
  auto xml = ReadFile(world_file, std::size_t{1} << 26);
  if (!xml) return xml.error();
  auto models = ParseCaricWorld(*xml, world_file.string());
  if (!models) return models.error();
  TriangleMesh merged;
  for (const auto& model : *models) {
    const std::string what = world_file.string() + ": model '" + model.name + "'";
    const std::filesystem::path file = models_dir / model.mesh_path;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      return Error{what + ": mesh file " + file.string() + " (uri " + model.mesh_uri + ") not found"};
    }
    auto mesh = LoadMesh(file);
    if (!mesh) return Error{what + ": " + mesh.error().message};
    const Vec3& rpy = model.roll_pitch_yaw_rad;
    // p_world = R(roll, pitch, yaw) * (scale .* p) + position.
    merged.Append(
        mesh->Transformed(RotationFromYawPitchRoll(rpy.z(), rpy.y(), rpy.x()), model.position_m, model.scale));
  }
  return merged;
}

}  // namespace si
