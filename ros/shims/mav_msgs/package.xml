<?xml version="1.0"?>
<!-- swarm-inspect's empty stand-in for RotorS' mav_msgs (not in Debian): the CARIC baseline names
     mav_msgs in find_package but uses none of its types. See ros/shims/README.md. -->
<package format="2">
  <name>mav_msgs</name>
  <version>0.0.0</version>
  <description>Empty placeholder for mav_msgs (swarm-inspect shim): no message types.</description>
  <maintainer email="maintainers@swarm-inspect.invalid">swarm-inspect maintainers</maintainer>
  <license>swarm-inspect (see the repository)</license>

  <buildtool_depend>catkin</buildtool_depend>
</package>
