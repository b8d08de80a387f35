# An empty catkin package: it exists only so that find_package(catkin COMPONENTS mav_msgs) succeeds.
cmake_minimum_required(VERSION 3.7)
project(mav_msgs)

find_package(catkin REQUIRED)
catkin_package()
