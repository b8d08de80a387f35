<?xml version="1.0"?>
<launch>
  <arg name="scenario" default="mbs"/>
  <arg name="rviz" default="true"/>

  <!-- The world -->
  <include file="$(find gazebo_ros)/launch/empty_world.launch">
    <arg name="world_name" value="$(find caric_mission)/worlds/$(arg scenario).world"/>
    <arg name="paused" value="false"/>
  </include>

  <!-- The ground station -->
  <include file="$(find caric_mission)/launch/spawn_gcs.launch">
    <arg name="x" value="-2.0"/>
    <arg name="y" value="08.0"/>
    <arg name="z" value="1.0"/>
  </include>

  <include file="$(find caric_mission)/launch/spawn_uav.launch">
    <arg name="namespace" value="jurong"/>
    <arg name="role" value="explorer"/>
    <arg name="start_x" value="00.0"/>
    <arg name="start_y" value="05.0"/>
    <arg name="model" value="$(find caric_mission)/urdf/hexa.xacro"/>
  </include>

  <group>
    <include file="$(find caric_mission)/launch/spawn_uav.launch">
      <arg name="namespace" value="raffles"/>
      <arg name="role" value="explorer"/>
      <arg name="start_x" value="31.0"/>
      <arg name="start_y" value="00.0"/>
    </include>
  </group>

  <include file="$(find caric_mission)/launch/spawn_uav.launch">
    <arg name="namespace" value="changi"/>
    <arg name="role" value="photographer"/>
    <arg name="start_x" value="0"/>
    <arg name="start_y" value="4"/>
  </include>

  <node name="caric_mission_manager" pkg="caric_mission" type="caric_mission_node" output="screen">
    <param name="mission_duration" type="double" value="1800.0"/>
    <param name="interest_points" value="$(find caric_mission)/models/$(arg scenario)/$(arg scenario)_interest_points.pcd"/>
  </node>

  <node name="rviz" pkg="rviz" type="rviz" if="$(arg rviz)"/>
</launch>
