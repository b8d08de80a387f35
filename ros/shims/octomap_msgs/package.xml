<?xml version="1.0"?>
<!-- swarm-inspect's stand-in for octomap_msgs (not in Debian 12): the message type and the
     conversions header that the CARIC baseline includes but never uses. See ros/shims/README.md. -->
<package format="2">
  <name>octomap_msgs</name>
  <version>0.0.0</version>
  <description>Octomap message type and an include-only conversions.h (swarm-inspect shim).</description>
  <maintainer email="maintainers@swarm-inspect.invalid">swarm-inspect maintainers</maintainer>
  <license>swarm-inspect (see the repository)</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
