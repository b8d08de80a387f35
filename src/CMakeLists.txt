# One library per module; each lists its sources explicitly. Include paths are rooted at src/, so
# code includes "core/error.h", "world/ray_caster.h", ...

add_library(si_core
  core/file.cpp
  core/math.cpp
  core/parse.cpp
  core/strict_yaml.cpp)
add_library(si::core ALIAS si_core)
target_include_directories(si_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# yaml-cpp is public: core/strict_yaml.h hands out YAML::Node (every YAML file this project reads).
target_link_libraries(si_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE si_options)

add_library(si_world
  world/interest_point.cpp
  world/mesh.cpp
  world/mesh_io.cpp
  world/oriented_box.cpp
  world/ray_caster.cpp
  world/triangle_geometry.cpp)
add_library(si::world ALIAS si_world)
# Embree's handles live in an anonymous-namespace wrapper that a unity build (the asan preset) would
# put in another file's translation unit (g++ -Wsubobject-linkage): compiled on its own.
set_source_files_properties(world/ray_caster.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(si_world PUBLIC si::core PRIVATE embree TBB::tbb si_options)

add_library(si_scenario
  scenario/scenario.cpp
  scenario/pcd.cpp
  scenario/scenario_yaml.cpp
  scenario/export.cpp
  scenario/load.cpp
  scenario/single_box.cpp
  scenario/site_measures.cpp
  scenario/caric/box_description.cpp
  scenario/caric/launch_file.cpp
  scenario/caric/world_file.cpp
  scenario/caric/caric_scenario.cpp
  scenario/builtin/builtin.cpp
  scenario/builtin/solids.cpp
  scenario/builtin/towers_layout.cpp
  scenario/builtin/towers.cpp
  scenario/builtin/cranes.cpp
  scenario/builtin/random_structure.cpp
  scenario/builtin/random_parts.cpp
  scenario/builtin/random_clutter.cpp
  scenario/builtin/hangar.cpp
  scenario/builtin/facade.cpp
  scenario/builtin/sky_deck.cpp
  scenario/builtin/towers_dense.cpp)
add_library(si::scenario ALIAS si_scenario)
target_link_libraries(si_scenario PUBLIC si::world PRIVATE yaml-cpp tinyxml2::tinyxml2 fmt::fmt si_options)

add_library(si_sim
  sim/comms.cpp
  sim/depth_camera.cpp
  sim/faults.cpp
  sim/faults_yaml.cpp
  sim/fleet.cpp
  sim/gimbal.cpp
  sim/lidar.cpp
  sim/message_bus.cpp
  sim/messages.cpp
  sim/mission.cpp
  sim/model.cpp
  sim/physics.cpp
  sim/planner.cpp
  sim/planner_host.cpp
  sim/recorder.cpp
  sim/replay.cpp
  sim/result_json.cpp
  sim/scoring.cpp
  sim/sensors.cpp
  sim/state.cpp
  sim/step.cpp
  sim/vehicle.cpp)
add_library(si::sim ALIAS si_sim)
target_link_libraries(si_sim PUBLIC si::scenario PRIVATE TBB::tbb yaml-cpp nlohmann_json::nlohmann_json si_options)

# CARIC's interface on the simulator, without ROS (the `ros` command's ROS node converts its values).
add_library(si_bridge
  bridge/caric_bridge.cpp
  bridge/caric_commands.cpp
  bridge/ppcom_router.cpp)
add_library(si::bridge ALIAS si_bridge)
target_link_libraries(si_bridge PUBLIC si::sim PRIVATE si_options)

add_library(si_strategies
  strategies/hover.cpp
  strategies/registry.cpp
  strategies/waypoints.cpp)
add_library(si::strategies ALIAS si_strategies)
target_link_libraries(si_strategies PUBLIC si::sim si::caric si::peers si::coverage si::cyclops PRIVATE yaml-cpp si_options)

add_library(si_map
  map/voxel_map.cpp
  map/submap.cpp
  map/map_update.cpp)
add_library(si::map ALIAS si_map)
target_link_libraries(si_map PUBLIC si::world PRIVATE si_options)

add_library(si_search
  search/astar.cpp
  search/layer_search.cpp
  search/separation.cpp
  search/spiral.cpp)
add_library(si::search ALIAS si_search)
target_link_libraries(si_search PUBLIC si::map PRIVATE si_options)

add_library(si_caric
  caric/team_assignment.cpp
  caric/task_area.cpp
  caric/caric_config.cpp
  caric/caric_messages.cpp
  caric/caric_strategy.cpp
  caric/gcs_planner.cpp
  caric/caric_vehicle_state.cpp
  caric/caric_team_ledger.cpp
  caric/caric_motion.cpp
  caric/caric_relay.cpp
  caric/caric_takeoff.cpp
  caric/caric_transitions.cpp
  caric/caric_phases.cpp
  caric/caric_explorer_phases.cpp
  caric/caric_photographer_phases.cpp
  caric/caric_vehicle_planner.cpp)
add_library(si::caric ALIAS si_caric)
target_link_libraries(si_caric PUBLIC si::search si::sim PRIVATE yaml-cpp si_options)

# Route solvers the strategies share (tours, 2-opt): the peers and coverage both use them.
add_library(si_routing
  routing/tour.cpp)
add_library(si::routing ALIAS si_routing)
target_link_libraries(si_routing PUBLIC si::core PRIVATE si_options)

add_library(si_peers
  peers/frontier_map.cpp
  peers/frontier_clusters.cpp
  peers/viewpoints.cpp
  peers/frontier_explorer.cpp
  peers/frontier_approach.cpp
  peers/racer_cells.cpp
  peers/racer_planner.cpp
  peers/peer_config.cpp
  peers/surface_aim.cpp
  peers/free_space_search.cpp
  peers/takeoff.cpp
  peers/peer_strategies.cpp)
add_library(si::peers ALIAS si_peers)
target_link_libraries(si_peers PUBLIC si::search si::sim PRIVATE si::routing yaml-cpp si_options)

add_library(si_coverage
  coverage/coverage_config.cpp
  coverage/coverage_map.cpp
  coverage/mapping_route.cpp
  coverage/view_planning.cpp
  coverage/frontier_probe.cpp
  coverage/tour_split.cpp
  coverage/tour_update.cpp
  coverage/coverage_vehicle_state.cpp
  coverage/coverage_team_ledger.cpp
  coverage/coverage_takeoff.cpp
  coverage/coverage_pilot.cpp
  coverage/coverage_views.cpp
  coverage/coverage_phases.cpp
  coverage/coverage_explorer_phases.cpp
  coverage/coverage_photographer_phases.cpp
  coverage/coverage_shared_phases.cpp
  coverage/coverage_planner.cpp
  coverage/coverage_strategy.cpp)
add_library(si::coverage ALIAS si_coverage)
target_link_libraries(si_coverage PUBLIC si::search si::sim PRIVATE si::routing yaml-cpp si_options)

add_library(si_cyclops
  cyclops/lattice.cpp
  cyclops/cyclops_config.cpp
  cyclops/cyclops_planner.cpp
  cyclops/cyclops_knowledge.cpp
  cyclops/cyclops_escape.cpp
  cyclops/escape_map.cpp
  cyclops/cyclops_strategy.cpp)
add_library(si::cyclops ALIAS si_cyclops)
target_link_libraries(si_cyclops PUBLIC si::sim si::search PRIVATE yaml-cpp fmt::fmt si_options)

add_library(si_bench
  bench/suite.cpp
  bench/trial_result.cpp
  bench/svg_plot.cpp
  bench/report.cpp
  bench/safety.cpp
  bench/structures.cpp
  bench/emit.cpp)
add_library(si::bench ALIAS si_bench)
target_link_libraries(si_bench PUBLIC si::strategies PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt si_options)
