#pragma once
// `swarm-inspect ros`: the simulator behind CARIC's ROS 1 interface, for participants' nodes
// (apps/ros/ros_node.h). A build without ROS (-DSI_ROS=OFF, the default) has the command too: it says
// how to get ROS and exits 2.

#include <CLI/CLI.hpp>
#include <functional>

namespace si::cli {

void AddRosCommand(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
