# The view command's HTTP server, on Debian's cpp-httplib (libcpp-httplib-dev). It is the only file that
# includes httplib.h, compiled apart so that the library's pkg-config flags (its CPPHTTPLIB_* macros,
# which must match how the library was built) reach no other file, nor a unity build of the CLI.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(si_static_server OBJECT cli/static_server.cpp)
target_link_libraries(si_static_server PRIVATE si::core si_options PkgConfig::CPP_HTTPLIB Threads::Threads)
si_no_pch(si_static_server)

# The pages and the comparison of run folders (report.html, compare.html and its text): no argv, no
# files but the run folders they read, so that cli_tests can call them on runs made in the test.
add_library(si_cli_reports STATIC
  cli/report_parts.cpp
  cli/report_html.cpp
  cli/result_reader.cpp
  cli/run_folder.cpp
  cli/run_facts.cpp
  cli/run_comparison.cpp
  cli/compare_tables.cpp
  cli/compare_notes.cpp
  cli/compare_text.cpp
  cli/compare_html.cpp)
target_include_directories(si_cli_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(si_cli_reports PUBLIC si::bench PRIVATE nlohmann_json::nlohmann_json fmt::fmt si_options)

add_executable(swarm-inspect
  cli/main.cpp
  cli/progress_line.cpp
  cli/mission_outputs.cpp
  cli/run_command.cpp
  cli/scenario_commands.cpp
  cli/strategy_commands.cpp
  cli/score_view_command.cpp
  cli/view_command.cpp
  cli/replay_command.cpp
  cli/compare_command.cpp
  cli/bench_command.cpp
  cli/ros_command.cpp
  cli/trial_runner.cpp)
target_link_libraries(swarm-inspect PRIVATE si_cli_reports si::strategies si::bench si::bridge CLI11::CLI11 nlohmann_json::nlohmann_json
                                            fmt::fmt si_options Threads::Threads si_static_server)
# `swarm-inspect view` serves the viewer built in the source tree (make build runs npm ci + vite build).
target_compile_definitions(swarm-inspect PRIVATE SI_VIEWER_DIST_DIR="${PROJECT_SOURCE_DIR}/viewer/dist")

# `swarm-inspect ros` (-DSI_ROS=ON, `make ros`): the ROS 1 node of apps/ros, on Debian's ROS packages
# (scripts/install-ros-deps.sh). Only ros_node.cpp sees ROS headers; the ppcom service type is generated
# at build time from our own ros/shims/caric_mission/srv/CreatePPComTopic.srv with Debian's gencpp.
if(SI_ROS)
  pkg_check_modules(ROS1 REQUIRED IMPORTED_TARGET roscpp rosgraph_msgs std_msgs geometry_msgs nav_msgs sensor_msgs
                    trajectory_msgs topic_tools)
  set(si_srv ${PROJECT_SOURCE_DIR}/ros/shims/caric_mission/srv/CreatePPComTopic.srv)
  set(si_srv_out ${CMAKE_CURRENT_BINARY_DIR}/ros_generated/caric_mission)
  add_custom_command(
    OUTPUT ${si_srv_out}/CreatePPComTopic.h ${si_srv_out}/CreatePPComTopicRequest.h
           ${si_srv_out}/CreatePPComTopicResponse.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${si_srv_out}
    COMMAND /usr/bin/python3 /usr/lib/gencpp/gen_cpp.py ${si_srv} -p caric_mission -o ${si_srv_out} -e /usr/share/gencpp
    DEPENDS ${si_srv}
    COMMENT "gencpp: caric_mission/CreatePPComTopic")
  # ROS 1's generated message headers do not compile as C++20: ros_node.cpp is C++17 and sees the bridge
  # through bridge_port.h only (bridge_port.cpp, C++20, implements it).
  add_library(si_ros_node OBJECT ros/ros_node.cpp ${si_srv_out}/CreatePPComTopic.h)
  set_target_properties(si_ros_node PROPERTIES CXX_STANDARD 17)
  target_include_directories(si_ros_node PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/ros_generated)
  target_link_libraries(si_ros_node PRIVATE PkgConfig::ROS1 si_options)
  si_no_pch(si_ros_node)
  target_sources(swarm-inspect PRIVATE ros/bridge_port.cpp)
  target_link_libraries(swarm-inspect PRIVATE si_ros_node)
  target_include_directories(swarm-inspect PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_source_files_properties(cli/ros_command.cpp PROPERTIES COMPILE_DEFINITIONS SI_HAVE_ROS)
endif()
