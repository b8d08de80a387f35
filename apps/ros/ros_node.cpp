#include "ros_node.h"

#include <caric_mission/CreatePPComTopic.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/PointCloud.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Duration.h>
#include <topic_tools/shape_shifter.h>
#include <trajectory_msgs/MultiDOFJointTrajectory.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <thread>

namespace si::rosnode {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::int64_t kOdometryPeriodTicks = 4;   // 100 Hz, as RotorS' odometry
constexpr std::int64_t kGimbalPeriodTicks = 8;     // 50 Hz
constexpr std::int64_t kDurationPeriodTicks = 40;  // 10 Hz
constexpr std::int64_t kBoxesPeriodTicks = 2000;   // every 5 s, as CARIC's stack
constexpr double kLateAfter_s = 0.1;               // a tick this far behind the target rate is late
// The command subscribers' queue: deep enough that roscpp never drops a command unseen (it would do so
// silently); the bridge applies the latest command of each tick and counts the ones it supersedes.
constexpr std::uint32_t kCommandQueue = 1000;
// The same for each ppcom topic's subscriber (the baseline sends its map as bursts of small strings).
constexpr std::uint32_t kPpcomInQueue = 10000;
// ppcom's relays keep CARIC's queue of 1 themselves, where it can be counted: of the messages routed to
// one target between two ticks, only the latest is handed on (roscpp counts a message as sent when it
// enters its own queue, so drops there could not be seen). roscpp's queue behind it is deeper, as at
// most one message a tick reaches it.
constexpr std::uint32_t kRelayWriteQueue = 100;
// What ppcom answers a good registration: the baseline's planner registers again until it reads this.
constexpr const char* kPpcomSuccess = "success lah!";

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int /*signal*/) { g_stop = 1; }

ros::Time Stamp(double t_s) { return ros::Time().fromSec(t_s); }

geometry_msgs::Quaternion ToMsg(const Quat& q) {
  geometry_msgs::Quaternion m;
  m.x = q[0];
  m.y = q[1];
  m.z = q[2];
  m.w = q[3];
  return m;
}

geometry_msgs::Vector3 ToMsg(const Triple& v) {
  geometry_msgs::Vector3 m;
  m.x = v[0];
  m.y = v[1];
  m.z = v[2];
  return m;
}

// A PointCloud2 field at `offset` of `datatype` (sensor_msgs::PointField's constants).
void AddField(sensor_msgs::PointCloud2& cloud, const char* name, std::uint32_t offset, std::uint8_t datatype) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = datatype;
  f.count = 1;
  cloud.fields.push_back(f);
}

void Put(std::uint8_t* at, float v) { std::memcpy(at, &v, sizeof v); }
void Put(std::uint8_t* at, double v) { std::memcpy(at, &v, sizeof v); }

sensor_msgs::PointCloud2 EmptyCloud(double t_s, std::size_t points, std::uint32_t point_step) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.stamp = Stamp(t_s);
  cloud.header.frame_id = "world";
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(points);
  cloud.is_bigendian = false;
  cloud.is_dense = true;
  cloud.point_step = point_step;
  cloud.row_step = point_step * cloud.width;
  cloud.data.resize(cloud.row_step);
  return cloud;
}

// cloud_inW: x, y, z (float32), world frame.
sensor_msgs::PointCloud2 ScanCloud(const PortScan& scan) {
  const std::size_t points = scan.xyz_m.size() / 3;
  sensor_msgs::PointCloud2 cloud = EmptyCloud(scan.time_s, points, 12);
  AddField(cloud, "x", 0, sensor_msgs::PointField::FLOAT32);
  AddField(cloud, "y", 4, sensor_msgs::PointField::FLOAT32);
  AddField(cloud, "z", 8, sensor_msgs::PointField::FLOAT32);
  if (!scan.xyz_m.empty()) std::memcpy(cloud.data.data(), scan.xyz_m.data(), 12 * points);
  return cloud;
}

// nbr_odom_cloud: x, y, z, intensity (node index) float32, t float64, then qx..qw, vx..vz, wx..wz float32.
sensor_msgs::PointCloud2 NeighbourCloud(const std::vector<PortNeighbour>& rows, double t_s) {
  constexpr std::uint32_t kStep = 64;
  sensor_msgs::PointCloud2 cloud = EmptyCloud(t_s, rows.size(), kStep);
  const char* f32[] = {"x", "y", "z", "intensity"};
  for (std::uint32_t k = 0; k < 4; ++k) AddField(cloud, f32[k], 4 * k, sensor_msgs::PointField::FLOAT32);
  AddField(cloud, "t", 16, sensor_msgs::PointField::FLOAT64);
  const char* rest[] = {"qx", "qy", "qz", "qw", "vx", "vy", "vz", "wx", "wy", "wz"};
  for (std::uint32_t k = 0; k < 10; ++k) AddField(cloud, rest[k], 24 + 4 * k, sensor_msgs::PointField::FLOAT32);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const PortNeighbour& r = rows[i];
    std::uint8_t* p = cloud.data.data() + i * kStep;
    const float head[] = {static_cast<float>(r.position_m[0]), static_cast<float>(r.position_m[1]),
                          static_cast<float>(r.position_m[2]), static_cast<float>(r.node)};
    for (int k = 0; k < 4; ++k) Put(p + 4 * k, head[k]);
    Put(p + 16, r.stamp_s);
    const double tail[] = {r.orientation[0],
                           r.orientation[1],
                           r.orientation[2],
                           r.orientation[3],
                           r.velocity_W_mps[0],
                           r.velocity_W_mps[1],
                           r.velocity_W_mps[2],
                           r.angular_velocity_W_rps[0],
                           r.angular_velocity_W_rps[1],
                           r.angular_velocity_W_rps[2]};
    for (int k = 0; k < 10; ++k) Put(p + 24 + 4 * k, static_cast<float>(tail[k]));
  }
  return cloud;
}

// One vehicle's topics.
struct VehicleTopics {
  ros::Publisher odometry, cloud, neighbours, gimbal, duration;
  ros::Subscriber trajectory, gimbal_command;
};

// ppcom: the service, one subscriber per registered topic, one relay publisher per (topic, target).
class Ppcom {
 public:
  Ppcom(ros::NodeHandle& nh, BridgePort& bridge, ServeStats& stats) : nh_(nh), bridge_(bridge), stats_(stats) {
    service_ = nh_.advertiseService("/create_ppcom_topic", &Ppcom::Register, this);
  }

 private:
  bool Register(
      ros::ServiceEvent<caric_mission::CreatePPComTopic::Request, caric_mission::CreatePPComTopic::Response>& event) {
    const auto& req = event.getRequest();
    auto& res = event.getResponse();
    const std::string error = bridge_.Register(req.source, req.targets, req.topic_name);
    if (!error.empty()) {
      res.result = error;
      ROS_WARN_STREAM("swarm-inspect: " << error);
      return true;
    }
    callers_[event.getCallerName()] = req.source;
    std::string targets;
    for (const std::string& t : req.targets) targets += (targets.empty() ? "" : ",") + t;
    stats_.registrations.push_back(req.source + " -> " + targets + " on " + req.topic_name + " (" + req.package_name +
                                   "/" + req.message_type + ")");
    if (subscribers_.count(req.topic_name) == 0) {
      const std::string topic = req.topic_name;
      subscribers_[topic] = nh_.subscribe<topic_tools::ShapeShifter>(
          topic, kPpcomInQueue,
          boost::function<void(const ros::MessageEvent<topic_tools::ShapeShifter const>&)>(
              [this, topic](const ros::MessageEvent<topic_tools::ShapeShifter const>& e) { Relay(topic, e); }));
    }
    res.result = kPpcomSuccess;
    return true;
  }

  void Relay(const std::string& topic, const ros::MessageEvent<topic_tools::ShapeShifter const>& event) {
    const auto caller = callers_.find(event.getPublisherName());
    if (caller == callers_.end() || !bridge_.Registered(caller->second, topic)) {
      ++stats_.unrouted;
      return;
    }
    const boost::shared_ptr<const topic_tools::ShapeShifter> message = event.getConstMessage();
    bridge_.Sent(caller->second, message->size());
    for (const std::string& relay : bridge_.Route(caller->second, topic)) {
      Outgoing& out = outgoing_[relay];
      if (!out.publisher) out.publisher = message->advertise(nh_, relay, kRelayWriteQueue);
      // The queue of 1: a newer message to the same target replaces one not yet handed on.
      if (out.pending) {
        ++stats_.relays_dropped;
        ++stats_.dropped_to[relay];
      }
      out.pending = message;
      ++stats_.relayed;
      ++stats_.relayed_to[relay];
      ++stats_.relayed_from[caller->second + " " + topic];
    }
  }

 public:
  // Hands each relay topic's pending message to roscpp: once per tick, after the tick's callbacks.
  void Flush() {
    for (auto& [relay, out] : outgoing_) {
      if (!out.pending) continue;
      out.publisher.publish(*out.pending);
      out.pending.reset();
    }
  }

 private:
  ros::NodeHandle& nh_;
  BridgePort& bridge_;
  ServeStats& stats_;
  ros::ServiceServer service_;
  std::map<std::string, std::string> callers_;  // ROS node name -> its ppcom source name
  std::map<std::string, ros::Subscriber> subscribers_;
  // Per relay topic ("<topic>/<target>"): its publisher and the message waiting for the next Flush.
  struct Outgoing {
    ros::Publisher publisher;
    boost::shared_ptr<const topic_tools::ShapeShifter> pending;
  };
  std::map<std::string, Outgoing> outgoing_;
};

void Publish(BridgePort& bridge, std::vector<VehicleTopics>& topics, ros::Publisher& boxes,
             const std::vector<Triple>& box_vertices) {
  const std::int64_t tick = bridge.last_tick();
  const double t = bridge.time_s();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    VehicleTopics& v = topics[i];
    for (const PortScan& scan : bridge.TakeScans(i)) v.cloud.publish(ScanCloud(scan));
    if (!bridge.Alive(i)) continue;
    if (tick % kOdometryPeriodTicks == 0) {
      const PortOdometry o = bridge.Odometry(i);
      nav_msgs::Odometry m;
      m.header.stamp = Stamp(o.stamp_s);
      m.header.frame_id = "world";
      m.child_frame_id = bridge.node_names()[i + 1] + "/base_link";
      m.pose.pose.position.x = o.position_m[0];
      m.pose.pose.position.y = o.position_m[1];
      m.pose.pose.position.z = o.position_m[2];
      m.pose.pose.orientation = ToMsg(o.orientation);
      m.twist.twist.linear = ToMsg(o.linear_velocity_B_mps);
      m.twist.twist.angular = ToMsg(o.angular_velocity_B_rps);
      v.odometry.publish(m);
    }
    if (bridge.TopologyTick()) v.neighbours.publish(NeighbourCloud(bridge.Neighbours(i), t));
    if (tick % kGimbalPeriodTicks == 0) {
      const PortGimbal g = bridge.Gimbal(i);
      geometry_msgs::TwistStamped m;
      m.header.stamp = Stamp(t);
      m.twist.linear.y = g.pitch_rad;
      m.twist.linear.z = g.yaw_rad;
      m.twist.angular.y = g.pitch_rate_rps;
      m.twist.angular.z = g.yaw_rate_rps;
      v.gimbal.publish(m);
    }
    if (tick % kDurationPeriodTicks == 0) {
      std_msgs::Duration m;
      m.data = ros::Duration(bridge.TimeLeft_s());
      v.duration.publish(m);
    }
  }
  if (tick % kBoxesPeriodTicks == 0) {
    sensor_msgs::PointCloud m;
    m.header.stamp = Stamp(t);
    m.header.frame_id = "world";
    for (const Triple& c : box_vertices) {
      geometry_msgs::Point32 p;
      p.x = static_cast<float>(c[0]);
      p.y = static_cast<float>(c[1]);
      p.z = static_cast<float>(c[2]);
      m.points.push_back(p);
    }
    boxes.publish(m);
  }
}

}  // namespace

bool MasterReachable(std::string& error) {
  if (!ros::isInitialized()) {
    ros::M_string remappings;
    ros::init(remappings, "swarm_inspect", ros::init_options::NoSigintHandler);
  }
  if (!ros::master::check()) {
    error = "no ROS master at " + ros::master::getURI() + " (start roscore, or set ROS_MASTER_URI)";
    return false;
  }
  return true;
}

bool Serve(BridgePort& bridge, const ServeOptions& options, ServeStats& stats, std::string& error) {
  if (!MasterReachable(error)) return false;
  g_stop = 0;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  ros::NodeHandle nh;
  nh.setParam("/use_sim_time", true);
  ros::Publisher clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ros::Publisher boxes = nh.advertise<sensor_msgs::PointCloud>("/gcs/bounding_box_vertices", 10);
  stats = ServeStats{};
  Ppcom ppcom(nh, bridge, stats);
  std::vector<VehicleTopics> topics(bridge.vehicle_count());
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const std::string ns = "/" + bridge.node_names()[i + 1] + "/";
    VehicleTopics& v = topics[i];
    v.odometry = nh.advertise<nav_msgs::Odometry>(ns + "ground_truth/odometry", 10);
    v.cloud = nh.advertise<sensor_msgs::PointCloud2>(ns + "cloud_inW", 10);
    v.neighbours = nh.advertise<sensor_msgs::PointCloud2>(ns + "nbr_odom_cloud", 10);
    v.gimbal = nh.advertise<geometry_msgs::TwistStamped>(ns + "gimbal", 10);
    v.duration = nh.advertise<std_msgs::Duration>(ns + "mission_duration_remained", 10);
    v.trajectory = nh.subscribe<trajectory_msgs::MultiDOFJointTrajectory>(
        ns + "command/trajectory", kCommandQueue,
        boost::function<void(const trajectory_msgs::MultiDOFJointTrajectory::ConstPtr&)>(
            [&bridge, i](const trajectory_msgs::MultiDOFJointTrajectory::ConstPtr& m) {
              std::vector<PortTrajectoryPoint> points;
              for (const auto& p : m->points) {
                if (p.transforms.empty()) continue;  // a point without a pose cannot be flown
                PortTrajectoryPoint q;
                const auto& tf = p.transforms[0];
                q.position_m = {tf.translation.x, tf.translation.y, tf.translation.z};
                q.rotation = {tf.rotation.x, tf.rotation.y, tf.rotation.z, tf.rotation.w};
                if (!p.velocities.empty()) {
                  q.velocity_mps = {p.velocities[0].linear.x, p.velocities[0].linear.y, p.velocities[0].linear.z};
                }
                if (!p.accelerations.empty()) {
                  q.acceleration_mps2 = {p.accelerations[0].linear.x, p.accelerations[0].linear.y,
                                         p.accelerations[0].linear.z};
                }
                points.push_back(q);
              }
              bridge.Trajectory(i, points);
            }));
    v.gimbal_command = nh.subscribe<geometry_msgs::Twist>(
        ns + "command/gimbal", kCommandQueue,
        boost::function<void(const geometry_msgs::Twist::ConstPtr&)>([&bridge,
                                                                      i](const geometry_msgs::Twist::ConstPtr& m) {
          bridge.GimbalCommand(i, {m->linear.x, m->linear.y, m->linear.z}, {m->angular.x, m->angular.y, m->angular.z});
        }));
  }
  const std::vector<Triple> box_vertices = bridge.BoxVertices();

  // The nodes start against a clock at 0; they may register and subscribe before the first tick.
  rosgraph_msgs::Clock now;
  now.clock = Stamp(0.0);
  clock_pub.publish(now);
  const Clock::time_point wait_until =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.startup_wait_s));
  while (!g_stop && ros::ok() && Clock::now() < wait_until) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    ppcom.Flush();
    clock_pub.publish(now);
  }

  const Clock::time_point start = Clock::now();
  while (!bridge.Done() && !g_stop && ros::ok()) {
    ros::getGlobalCallbackQueue()->callAvailable();
    ppcom.Flush();
    bridge.Step();
    ++stats.ticks;
    now.clock = Stamp(bridge.time_s());
    clock_pub.publish(now);
    Publish(bridge, topics, boxes, box_vertices);
    if (options.rate > 0) {
      // Hold the target rate: wait until the wall clock catches up with the simulated time.
      const double target_wall_s = bridge.time_s() / options.rate;
      const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
      if (wall_s < target_wall_s) {
        std::this_thread::sleep_for(std::chrono::duration<double>(target_wall_s - wall_s));
      } else if ((wall_s - target_wall_s) * options.rate > kLateAfter_s) {
        ++stats.late_ticks;
      }
    }
  }
  stats.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  stats.achieved_rate = stats.wall_s > 0 ? bridge.time_s() / stats.wall_s : 0.0;
  stats.stopped_by_signal = g_stop != 0 && !bridge.Done();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  ros::shutdown();
  return true;
}

}  // namespace si::rosnode
