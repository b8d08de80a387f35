add_executable(swarm-inspect
  cli/main.cpp
  cli/run_command.cpp
  cli/scenario_commands.cpp
  cli/score_view_command.cpp
  cli/bench_command.cpp
  cli/trial_runner.cpp)
target_link_libraries(swarm-inspect PRIVATE si::planners si::bench CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt si_options)
