<?xml version="1.0"?>
<!-- swarm-inspect's stand-in for CARIC's caric_mission package: only the ppcom service type that
     ROS 1 nodes written for CARIC call (/create_ppcom_topic). See ros/shims/README.md. -->
<package format="2">
  <name>caric_mission</name>
  <version>0.0.0</version>
  <description>CreatePPComTopic service type of the CARIC interface (swarm-inspect shim).</description>
  <maintainer email="maintainers@swarm-inspect.invalid">swarm-inspect maintainers</maintainer>
  <license>swarm-inspect (see the repository)</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
