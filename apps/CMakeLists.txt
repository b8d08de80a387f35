# The view command's HTTP server, on Debian's cpp-httplib (libcpp-httplib-dev). It is the only file that
# includes httplib.h, compiled apart so that the library's pkg-config flags (its CPPHTTPLIB_* macros,
# which must match how the library was built) reach no other file, nor a unity build of the CLI.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(si_static_server OBJECT cli/static_server.cpp)
target_link_libraries(si_static_server PRIVATE si::core si_options PkgConfig::CPP_HTTPLIB Threads::Threads)
si_no_pch(si_static_server)

add_executable(swarm-inspect
  cli/main.cpp
  cli/progress_line.cpp
  cli/mission_outputs.cpp
  cli/report_html.cpp
  cli/run_command.cpp
  cli/scenario_commands.cpp
  cli/strategy_commands.cpp
  cli/score_view_command.cpp
  cli/view_command.cpp
  cli/bench_command.cpp
  cli/trial_runner.cpp)
target_link_libraries(swarm-inspect PRIVATE si::planners si::bench CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
                                            si_options Threads::Threads si_static_server)
# `swarm-inspect view` serves the viewer built in the source tree (make build runs npm ci + vite build).
target_compile_definitions(swarm-inspect PRIVATE SI_VIEWER_DIST_DIR="${PROJECT_SOURCE_DIR}/viewer/dist")
