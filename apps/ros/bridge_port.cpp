#include "bridge_port.h"

#include "bridge/caric_bridge.h"

namespace si::rosnode {
namespace {

Triple ToTriple(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Quat ToQuat(const bridge::Quaternion& q) { return {q.x, q.y, q.z, q.w}; }
Vec3 ToVec3(const Triple& t) { return {t[0], t[1], t[2]}; }

class Port final : public BridgePort {
 public:
  explicit Port(bridge::CaricBridge& bridge) : b_(bridge) {}

  std::size_t vehicle_count() const override { return b_.vehicle_count(); }
  const std::vector<std::string>& node_names() const override { return b_.node_names(); }
  double time_s() const override { return b_.time_s(); }
  std::int64_t last_tick() const override { return b_.state().tick - 1; }
  bool Done() const override { return b_.Done(); }
  void Step() override { b_.Step(); }

  bool Alive(std::size_t vehicle) const override { return b_.Alive(vehicle); }
  PortOdometry Odometry(std::size_t vehicle) const override {
    const bridge::Odometry o = b_.OdometryOf(vehicle);
    return {o.stamp_s, ToTriple(o.position_m), ToQuat(o.orientation), ToTriple(o.linear_velocity_B_mps),
            ToTriple(o.angular_velocity_B_rps)};
  }
  std::vector<PortNeighbour> Neighbours(std::size_t vehicle) const override {
    std::vector<PortNeighbour> out;
    for (const bridge::NeighbourRow& r : b_.NeighboursOf(vehicle)) {
      out.push_back({static_cast<std::uint32_t>(r.node), r.stamp_s, ToTriple(r.position_m), ToQuat(r.orientation),
                     ToTriple(r.velocity_W_mps), ToTriple(r.angular_velocity_W_rps)});
    }
    return out;
  }
  PortGimbal Gimbal(std::size_t vehicle) const override {
    const sim::GimbalState& g = b_.GimbalOf(vehicle);
    return {g.pitch_rad, g.yaw_rad, g.pitch_rate_rps, g.yaw_rate_rps};
  }
  double TimeLeft_s() const override { return b_.TimeLeft_s(); }
  std::vector<PortScan> TakeScans(std::size_t vehicle) override {
    std::vector<PortScan> out;
    for (const sim::LidarScan& scan : b_.TakeScans(vehicle)) {
      PortScan s;
      s.time_s = scan.time_s;
      s.xyz_m.reserve(3 * scan.points_W_m.size());
      for (const Vec3& p : scan.points_W_m) {
        for (int k = 0; k < 3; ++k) s.xyz_m.push_back(static_cast<float>(p[k]));
      }
      out.push_back(std::move(s));
    }
    return out;
  }
  bool TopologyTick() const override { return b_.TopologyTick(); }
  std::vector<Triple> BoxVertices() const override {
    std::vector<Triple> out;
    for (const Vec3& c : bridge::BoxVertices(*b_.model().scenario)) out.push_back(ToTriple(c));
    return out;
  }

  void Trajectory(std::size_t vehicle, const std::vector<PortTrajectoryPoint>& points) override {
    bridge::TrajectoryCommand c;
    for (const PortTrajectoryPoint& p : points) {
      c.points.push_back({ToVec3(p.position_m),
                          {p.rotation[0], p.rotation[1], p.rotation[2], p.rotation[3]},
                          ToVec3(p.velocity_mps),
                          ToVec3(p.acceleration_mps2)});
    }
    b_.Trajectory(vehicle, c);
  }
  void GimbalCommand(std::size_t vehicle, const Triple& linear, const Triple& angular) override {
    b_.Gimbal(vehicle, bridge::GimbalTwist{ToVec3(linear), ToVec3(angular)});
  }

  std::string Register(const std::string& source, const std::vector<std::string>& targets,
                       const std::string& topic) override {
    const Status s = b_.ppcom().Register(source, targets, topic);
    return s ? std::string() : s.error().message;
  }
  bool Registered(const std::string& source, const std::string& topic) const override {
    return b_.ppcom().Registered(source, topic);
  }
  std::vector<std::string> Route(const std::string& source, const std::string& topic) const override {
    std::vector<std::string> out;
    for (const std::size_t target : b_.ppcom().Route(source, topic, b_.state().topology, b_.AliveNodes())) {
      out.push_back(b_.ppcom().RelayTopic(topic, target));
    }
    return out;
  }
  void Sent(const std::string& source, std::size_t bytes) override { b_.CountPpcomSent(source, bytes); }

 private:
  bridge::CaricBridge& b_;
};

}  // namespace

std::unique_ptr<BridgePort> MakeBridgePort(bridge::CaricBridge& bridge) { return std::make_unique<Port>(bridge); }

}  // namespace si::rosnode
