# Generates the C++ (and Python) code of caric_mission/CreatePPComTopic from srv/CreatePPComTopic.srv.
# The service's MD5 sum comes from that file's fields, so they must stay exactly as they are.
cmake_minimum_required(VERSION 3.7)
project(caric_mission)

find_package(catkin REQUIRED COMPONENTS message_generation)

add_service_files(FILES CreatePPComTopic.srv)
# The service has only built-in types (string, string[]), so it depends on no other message package.
generate_messages()

catkin_package(CATKIN_DEPENDS message_runtime)
