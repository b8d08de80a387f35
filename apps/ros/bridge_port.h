#pragma once
// What the ROS node needs of the bridge (bridge::CaricBridge, PpcomRouter), in types a C++17
// translation unit can include: ROS 1's generated message headers do not compile as C++20 (they use
// std::allocator<void>::rebind), so ros_node.cpp is C++17 and sees the simulator only through this.
// bridge_port.cpp (C++20) implements it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace si::bridge {
class CaricBridge;
}

namespace si::rosnode {

using Triple = std::array<double, 3>;
using Quat = std::array<double, 4>;  // x, y, z, w

struct PortOdometry {
  double stamp_s = 0.0;
  Triple position_m{};
  Quat orientation{0, 0, 0, 1};
  Triple linear_velocity_B_mps{};
  Triple angular_velocity_B_rps{};
};

struct PortNeighbour {
  std::uint32_t node = 0;  // roster index: 0 the GCS
  double stamp_s = 0.0;
  Triple position_m{};
  Quat orientation{0, 0, 0, 1};
  Triple velocity_W_mps{};
  Triple angular_velocity_W_rps{};
};

struct PortScan {
  double time_s = 0.0;
  std::vector<float> xyz_m;  // x, y, z of each point, world frame
};

struct PortGimbal {
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  double pitch_rate_rps = 0.0;
  double yaw_rate_rps = 0.0;
};

struct PortTrajectoryPoint {
  Triple position_m{};
  Quat rotation{0, 0, 0, 1};
  Triple velocity_mps{};
  Triple acceleration_mps2{};
};

class BridgePort {
 public:
  virtual ~BridgePort() = default;

  [[nodiscard]] virtual std::size_t vehicle_count() const = 0;
  // Roster order: "gcs", then the vehicles.
  [[nodiscard]] virtual const std::vector<std::string>& node_names() const = 0;
  [[nodiscard]] virtual double time_s() const = 0;
  [[nodiscard]] virtual std::int64_t last_tick() const = 0;  // the tick just stepped
  [[nodiscard]] virtual bool Done() const = 0;
  virtual void Step() = 0;

  [[nodiscard]] virtual bool Alive(std::size_t vehicle) const = 0;
  [[nodiscard]] virtual PortOdometry Odometry(std::size_t vehicle) const = 0;
  [[nodiscard]] virtual std::vector<PortNeighbour> Neighbours(std::size_t vehicle) const = 0;
  [[nodiscard]] virtual PortGimbal Gimbal(std::size_t vehicle) const = 0;
  [[nodiscard]] virtual double TimeLeft_s() const = 0;
  [[nodiscard]] virtual std::vector<PortScan> TakeScans(std::size_t vehicle) = 0;
  [[nodiscard]] virtual bool TopologyTick() const = 0;
  [[nodiscard]] virtual std::vector<Triple> BoxVertices() const = 0;

  virtual void Trajectory(std::size_t vehicle, const std::vector<PortTrajectoryPoint>& points) = 0;
  virtual void GimbalCommand(std::size_t vehicle, const Triple& linear, const Triple& angular) = 0;

  // ppcom: the error message, or empty when registered.
  virtual std::string Register(const std::string& source, const std::vector<std::string>& targets,
                               const std::string& topic) = 0;
  [[nodiscard]] virtual bool Registered(const std::string& source, const std::string& topic) const = 0;
  // The relay topics ("<topic>/<target>") a message published now by `source` on `topic` goes to.
  [[nodiscard]] virtual std::vector<std::string> Route(const std::string& source, const std::string& topic) const = 0;
  // `source` published a message of `bytes` on a topic it registered: what the result counts as sent.
  virtual void Sent(const std::string& source, std::size_t bytes) = 0;
};

std::unique_ptr<BridgePort> MakeBridgePort(bridge::CaricBridge& bridge);

}  // namespace si::rosnode
