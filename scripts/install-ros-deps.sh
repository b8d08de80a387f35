#!/usr/bin/env bash
# Installs the Debian 12 packages needed to build and run ROS 1 nodes: the ROS bridge of issue 16 and
# the unmodified CARIC reference baseline it is tested with (scripts/build-caric-baseline.sh).
# Debian 12 ships ROS 1 itself (roscpp 1.15, catkin 0.8), so everything comes from apt-get; nothing is
# fetched from elsewhere. Idempotent like install-deps.sh: installs only what is missing, and does
# nothing (no apt-get update, no root needed) when everything is already there.
# See docs/caric-rules.md §15.4 (building the unmodified baseline on Debian 12).
set -euo pipefail

# ros-core: roscore (rosmaster, rosout) and the rostopic/rosnode/... command-line tools.
# catkin and ros-message-generation: the build system and the .msg/.srv code generator.
# The -dev packages: the C++ headers and libraries the baseline includes and links (roscpp,
# message_filters' approximate-time synchroniser, pcl_ros/pcl_conversions, tf/tf2, the messages).
# libtopic-tools-dev: topic_tools::ShapeShifter, which a bridge relaying messages of any type needs.
# ros-std-msgs: std_msgs' .msg definitions (libstd-msgs-dev has only the generated headers), which
# message generation needs for ros/shims/octomap_msgs' Octomap.msg (it has a std_msgs/Header).
# liboctomap-dev: octomap itself (the baseline includes octomap/octomap.h; Debian has no octomap_msgs,
# which ros/shims/octomap_msgs stands in for).
# python3-roslaunch and rosbash: roslaunch and rosrun for starting the nodes.
packages=(
  ros-core catkin ros-message-generation ros-message-runtime
  libroscpp-dev libmessage-filters-dev libtopic-tools-dev
  libpcl-ros-dev libpcl-conversions-dev
  libtf-dev libtf2-dev libtf2-geometry-msgs-dev
  ros-std-msgs libstd-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libsensor-msgs-dev
  libtrajectory-msgs-dev libvisualization-msgs-dev
  liboctomap-dev
  python3-roslaunch rosbash
)

# shellcheck source=apt-missing.sh
source "$(dirname "$0")/apt-missing.sh"
mapfile -t missing < <(apt_missing "${packages[@]}")
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
apt_install install-ros-deps "${missing[@]}"
