#include "sim/replay.h"

#include <cstring>

#include "core/file.h"

namespace si::sim {
namespace {

constexpr std::uint32_t kFrameTag = 0x4D415246;  // "FRAM"
constexpr std::uint32_t kEndTag = 0x21444E45;    // "END!"
constexpr std::size_t kMaxReplayBytes = std::size_t{4} << 30;

class Encoder {
 public:
  explicit Encoder(std::ofstream& out) : out_(out) {}
  template <class T>
  void Put(T value) {
    out_.write(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void F32(double value) { Put(static_cast<float>(value)); }
  void Vec(const Vec3& v) {
    F32(v.x());
    F32(v.y());
    F32(v.z());
  }

 private:
  std::ofstream& out_;
};

// At most kMaxStatusBytes, anything outside printable ASCII replaced by '?'.
std::string SanitizeStatus(const std::string& status) {
  std::string out = status.substr(0, kMaxStatusBytes);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  }
  return out;
}

class Decoder {
 public:
  Decoder(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}
  template <class T>
  T Get(const char* what) {
    Need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof value);
    pos_ += sizeof value;
    return value;
  }
  double F32(const char* what) {
    const float value = Get<float>(what);
    if (!std::isfinite(value)) Fail(std::string(what) + " is not finite");
    return static_cast<double>(value);
  }
  Vec3 Vec(const char* what) {
    const double x = F32(what);
    const double y = F32(what);
    return Vec3(x, y, F32(what));
  }
  // A count whose items take at least `item_bytes` each: checked against what is left before allocating.
  std::size_t Count(std::size_t value, std::size_t item_bytes, const char* what) {
    if (item_bytes > 0 && value > (bytes_.size() - pos_) / item_bytes) {
      Fail(std::string(what) + " count " + std::to_string(value) + " does not fit in the remaining " +
           std::to_string(bytes_.size() - pos_) + " bytes");
    }
    return value;
  }
  void Need(std::size_t n, const char* what) {
    if (bytes_.size() - pos_ < n) Fail(std::string("truncated: expected ") + what);
  }
  [[noreturn]] void Fail(const std::string& what) const { FailAt(pos_, what); }
  [[noreturn]] void FailAt(std::size_t offset, const std::string& what) const {
    throw InputError(source_ + ": byte offset " + std::to_string(offset) + ": " + what);
  }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  [[nodiscard]] bool AtEnd() const { return pos_ == bytes_.size(); }
  std::string_view Take(std::size_t n, const char* what) {
    Need(n, what);
    auto view = bytes_.substr(pos_, n);
    pos_ += n;
    return view;
  }

 private:
  std::string_view bytes_;
  std::string source_;
  std::size_t pos_ = 0;
};

Replay Decode(std::string_view bytes, const std::string& source) {
  Decoder in(bytes, source);
  Replay replay;
  if (in.Take(sizeof kReplayMagic, "the 8-byte magic") != std::string_view(kReplayMagic, sizeof kReplayMagic)) {
    throw InputError(source + ": not a swarm-inspect replay (the file does not start with SIREPLAY)");
  }
  replay.version = in.Get<std::uint32_t>("the format version");
  if (replay.version != kReplayVersion) {
    in.Fail("format version " + std::to_string(replay.version) + " is not supported (this build reads " +
            std::to_string(kReplayVersion) + ")");
  }
  const auto header_bytes = in.Count(in.Get<std::uint32_t>("the header length"), 1, "header byte");
  replay.header_json = std::string(in.Take(header_bytes, "the header"));

  const auto vertices = in.Count(in.Get<std::uint32_t>("the vertex count"), 12, "vertex");
  replay.mesh.vertices_m.reserve(vertices);
  for (std::size_t i = 0; i < vertices; ++i) replay.mesh.vertices_m.push_back(in.Vec("a vertex").cast<float>());
  const auto triangles = in.Count(in.Get<std::uint32_t>("the triangle count"), 12, "triangle");
  replay.mesh.triangles.reserve(triangles);
  for (std::size_t i = 0; i < triangles; ++i) {
    std::array<std::uint32_t, 3> t{};
    for (auto& index : t) {
      index = in.Get<std::uint32_t>("a triangle index");
      if (index >= vertices) in.Fail("triangle index " + std::to_string(index) + " beyond the vertex count");
    }
    replay.mesh.triangles.push_back(t);
  }
  const auto points = in.Count(in.Get<std::uint32_t>("the interest-point count"), 24, "interest point");
  for (std::size_t i = 0; i < points; ++i) {
    InterestPoint p;
    p.id = static_cast<std::uint32_t>(i);
    p.position_m = in.Vec("an interest point");
    p.normal_W = in.Vec("an interest-point normal");
    replay.interest_points.push_back(p);
  }
  const auto boxes = in.Count(in.Get<std::uint32_t>("the box count"), 60, "box");
  for (std::size_t i = 0; i < boxes; ++i) {
    OrientedBox b;
    b.center_m = in.Vec("a box centre");
    b.size_m = in.Vec("a box size");
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) b.R_world_box(r, c) = in.F32("a box rotation");
    }
    replay.boxes.push_back(b);
  }
  replay.gcs_position_m = in.Vec("the GCS position");

  for (;;) {
    const auto tag = in.Get<std::uint32_t>("a frame or the end marker");
    if (tag == kEndTag) break;
    if (tag != kFrameTag) in.Fail("expected a frame tag (FRAM) or the end marker (END!)");
    ReplayFrame f;
    f.time_s = in.Get<double>("the frame time");
    f.score = in.Get<double>("the frame score");
    const auto n_vehicles = in.Count(in.Get<std::uint16_t>("the vehicle count"), 34, "vehicle");
    for (std::size_t i = 0; i < n_vehicles; ++i) {
      ReplayVehicle v;
      v.position_m = in.Vec("a vehicle position");
      v.yaw_rad = in.F32("a vehicle yaw");
      v.roll_rad = in.F32("a vehicle roll");
      v.pitch_rad = in.F32("a vehicle pitch");
      v.gimbal_pitch_rad = in.F32("a gimbal pitch");
      v.gimbal_yaw_rad = in.F32("a gimbal yaw");
      const auto alive = in.Get<std::uint8_t>("an alive flag");
      if (alive > 1) in.Fail("alive flag must be 0 or 1");
      v.alive = alive == 1;
      const auto length = in.Get<std::uint8_t>("a status length");
      if (length > kMaxStatusBytes) {
        in.FailAt(in.pos() - 1, "status length " + std::to_string(length) + " is over " + std::to_string(kMaxStatusBytes));
      }
      const std::size_t status_at = in.pos();
      v.status = std::string(in.Take(length, "a status"));
      for (std::size_t k = 0; k < v.status.size(); ++k) {
        const auto c = static_cast<unsigned char>(v.status[k]);
        if (c < 0x20 || c > 0x7e) {
          in.FailAt(status_at + k, "status byte " + std::to_string(status_at + k) + " is not printable ASCII");
        }
      }
      f.vehicles.push_back(v);
    }
    const auto n_detections = in.Count(in.Get<std::uint32_t>("the detection count"), 8, "detection");
    for (std::size_t i = 0; i < n_detections; ++i) {
      ReplayDetection d;
      d.point = in.Get<std::uint32_t>("a detection point");
      if (d.point >= points) in.Fail("detection of point " + std::to_string(d.point) + " beyond the point count");
      d.gcs_score = static_cast<float>(in.F32("a detection score"));
      f.detections.push_back(d);
    }
    const auto n_links = in.Count(in.Get<std::uint16_t>("the link count"), 4, "link");
    for (std::size_t i = 0; i < n_links; ++i) {
      const auto a = in.Get<std::uint16_t>("a link end");
      const auto b = in.Get<std::uint16_t>("a link end");
      if (a > n_vehicles || b > n_vehicles) in.Fail("link to a node beyond the vehicle count");
      f.links.emplace_back(a, b);
    }
    const auto n_lidar = in.Count(in.Get<std::uint32_t>("the lidar point count"), 12, "lidar point");
    for (std::size_t i = 0; i < n_lidar; ++i) f.lidar_points.push_back(in.Vec("a lidar point").cast<float>());
    replay.frames.push_back(std::move(f));
  }
  const auto frame_count = in.Get<std::uint32_t>("the frame count");
  if (frame_count != replay.frames.size()) {
    in.Fail("end marker says " + std::to_string(frame_count) + " frames, found " +
            std::to_string(replay.frames.size()));
  }
  if (!in.AtEnd()) in.Fail("bytes after the end marker");
  return replay;
}

}  // namespace

ReplayWriter::ReplayWriter(std::filesystem::path path, std::filesystem::path tmp)
    : path_(std::move(path)), tmp_(std::move(tmp)), out_(tmp_, std::ios::binary | std::ios::trunc) {}

ReplayWriter::~ReplayWriter() {
  if (!closed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

Expected<std::unique_ptr<ReplayWriter>> ReplayWriter::Open(const std::filesystem::path& path,
                                                           const std::string& header_json, const Scenario& scenario) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::unique_ptr<ReplayWriter> writer(new ReplayWriter(path, tmp));
  if (!writer->out_) return Error{tmp.string() + ": cannot create the replay file"};
  Encoder out(writer->out_);
  writer->out_.write(kReplayMagic, sizeof kReplayMagic);
  out.Put(kReplayVersion);
  out.Put(static_cast<std::uint32_t>(header_json.size()));
  writer->out_.write(header_json.data(), static_cast<std::streamsize>(header_json.size()));
  const TriangleMesh& mesh = scenario.mesh();
  out.Put(static_cast<std::uint32_t>(mesh.vertices_m.size()));
  for (const auto& v : mesh.vertices_m) writer->out_.write(reinterpret_cast<const char*>(v.data()), 12);
  out.Put(static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) writer->out_.write(reinterpret_cast<const char*>(t.data()), 12);
  out.Put(static_cast<std::uint32_t>(scenario.interest_points().size()));
  for (const auto& p : scenario.interest_points()) {
    out.Vec(p.position_m);
    out.Vec(p.normal_W);
  }
  out.Put(static_cast<std::uint32_t>(scenario.boxes().size()));
  for (const auto& b : scenario.boxes()) {
    out.Vec(b.center_m);
    out.Vec(b.size_m);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out.F32(b.R_world_box(r, c));
    }
  }
  out.Vec(scenario.gcs_position_m());
  return writer;
}

void ReplayWriter::Write(const ReplayFrame& frame) {
  Encoder out(out_);
  out.Put(kFrameTag);
  out.Put(frame.time_s);
  out.Put(frame.score);
  out.Put(static_cast<std::uint16_t>(frame.vehicles.size()));
  for (const auto& v : frame.vehicles) {
    out.Vec(v.position_m);
    for (double angle : {v.yaw_rad, v.roll_rad, v.pitch_rad, v.gimbal_pitch_rad, v.gimbal_yaw_rad}) out.F32(angle);
    out.Put(static_cast<std::uint8_t>(v.alive ? 1 : 0));
    const std::string status = SanitizeStatus(v.status);
    out.Put(static_cast<std::uint8_t>(status.size()));
    for (const char c : status) out.Put(c);
  }
  out.Put(static_cast<std::uint32_t>(frame.detections.size()));
  for (const auto& d : frame.detections) {
    out.Put(d.point);
    out.Put(d.gcs_score);
  }
  out.Put(static_cast<std::uint16_t>(frame.links.size()));
  for (const auto& [a, b] : frame.links) {
    out.Put(a);
    out.Put(b);
  }
  out.Put(static_cast<std::uint32_t>(frame.lidar_points.size()));
  for (const auto& p : frame.lidar_points) out_.write(reinterpret_cast<const char*>(p.data()), 12);
  ++frames_;
}

Status ReplayWriter::Close() {
  Encoder out(out_);
  out.Put(kEndTag);
  out.Put(frames_);
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  closed_ = true;
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp_, ec);
    return Error{tmp_.string() + ": write failed"};
  }
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) return Error{path_.string() + ": cannot rename the replay into place: " + ec.message()};
  return Ok{};
}

Expected<Replay> ParseReplay(std::string_view bytes, const std::string& source) {
  return Capture([&] { return Decode(bytes, source); });
}

Expected<Replay> LoadReplay(const std::filesystem::path& path) {
  auto bytes = ReadFile(path, kMaxReplayBytes);
  if (!bytes) return bytes.error();
  return ParseReplay(*bytes, path.string());
}

}  // namespace si::sim
