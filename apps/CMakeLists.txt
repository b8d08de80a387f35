add_executable(swarm-inspect
  cli/main.cpp
  cli/progress_line.cpp
  cli/report_html.cpp
  cli/run_command.cpp
  cli/scenario_commands.cpp
  cli/strategy_commands.cpp
  cli/score_view_command.cpp
  cli/static_server.cpp
  cli/view_command.cpp
  cli/bench_command.cpp
  cli/trial_runner.cpp)
target_link_libraries(swarm-inspect PRIVATE si::planners si::bench CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
                                            si_options Threads::Threads)
# `swarm-inspect view` serves the viewer built in the source tree (make build runs npm ci + vite build).
target_compile_definitions(swarm-inspect PRIVATE SI_VIEWER_DIST_DIR="${PROJECT_SOURCE_DIR}/viewer/dist")
