# Generates octomap_msgs/Octomap from msg/Octomap.msg and puts include/octomap_msgs/conversions.h
# next to the generated header in the workspace's devel/include: the CARIC baseline does not
# find_package(octomap_msgs), so it sees octomap_msgs headers only through devel/include (which every
# message package of the workspace exports), not through this package's own include directory.
cmake_minimum_required(VERSION 3.7)
project(octomap_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs)

add_message_files(FILES Octomap.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs)

# Copied at configure time (and again whenever the header changes) into devel/include/octomap_msgs/.
configure_file(include/octomap_msgs/conversions.h
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_INCLUDE_DESTINATION}/conversions.h COPYONLY)
# And installed beside the generated header for an install-space build.
install(FILES include/octomap_msgs/conversions.h DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
