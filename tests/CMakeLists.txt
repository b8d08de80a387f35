# One test executable per module, each registered with CTest. Tests write their small input files
# themselves (tests/test_util.h gives each test a temporary folder).
#
# Every test carries one tier label (ctest -L <label>):
#   unit     seconds each: modules, tiny-world missions, the golden hashes (make asan runs these);
#   mission  the long strategy missions and their quality bars (900 s towers missions, bench quick),
#            which are benchmarks more than tests: Release only (make test);
#   caric    every inspection strategy on the public CARIC sites (SKIPPED without a caric_mission);
#   browser  the web viewer in headless Chromium and the replay reader in Node;
#   slurm    the quick bench suite through a one-node Slurm cluster (root, Debian's slurm packages).

include(GoogleTest)

function(si_add_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE si::scenario GTest::gtest_main si_options)
  # Test files keep their helpers file-local under the same names: never merged by a unity build.
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

function(si_label_tests label)
  set_tests_properties(${ARGN} PROPERTIES LABELS ${label})
endfunction()

si_add_test(core_tests
  core/file_test.cpp
  core/math_test.cpp
  core/parse_test.cpp
  core/strict_yaml_test.cpp)

si_add_test(world_tests
  world/mesh_io_test.cpp
  world/oriented_box_test.cpp
  world/ray_caster_test.cpp
  world/body_overlap_test.cpp)

si_add_test(scenario_tests
  scenario/scenario_test.cpp
  scenario/pcd_test.cpp
  scenario/caric_import_test.cpp
  scenario/scenario_yaml_test.cpp
  scenario/export_test.cpp
  scenario/load_test.cpp
  scenario/site_measures_test.cpp)
# The CARIC checkout beside the repository, if any (site_measures_test.cpp skips without it).
target_compile_definitions(scenario_tests PRIVATE SI_CARIC_MISSION_DIR="${PROJECT_SOURCE_DIR}/../shared/caric_mission")

# The built-in generators and their sanity checks take a few seconds: a test target of their own so
# that CTest runs it beside the others.
si_add_test(builtin_tests
  scenario/builtin_test.cpp
  scenario/random_structure_test.cpp)

si_add_test(cli_tests
  cli/cli_test.cpp
  cli/view_report_test.cpp
  cli/compare_test.cpp
  cli/compare_cli_test.cpp)
target_compile_definitions(cli_tests PRIVATE SI_CLI_PATH="$<TARGET_FILE:swarm-inspect>")
add_dependencies(cli_tests swarm-inspect)
target_link_libraries(cli_tests PRIVATE si_cli_reports nlohmann_json::nlohmann_json fmt::fmt)

si_add_test(sim_tests
  sim/depth_camera_test.cpp
  sim/gimbal_test.cpp
  sim/lidar_test.cpp
  sim/scoring_test.cpp
  sim/step_test.cpp
  sim/vehicle_test.cpp)
target_link_libraries(sim_tests PRIVATE si::sim)

# Whole missions on tiny worlds: comms, fleets, collisions, faults, determinism, replays.
si_add_test(mission_tests
  sim/comms_test.cpp
  sim/faults_test.cpp
  sim/fleet_test.cpp
  sim/mission_test.cpp
  sim/replay_test.cpp)
target_link_libraries(mission_tests PRIVATE si::strategies)

si_add_test(map_tests
  map/voxel_map_test.cpp
  map/submap_test.cpp
  map/map_update_test.cpp
  map/voxel_traversal_test.cpp)
target_link_libraries(map_tests PRIVATE si::map)

si_add_test(search_tests
  search/astar_test.cpp
  search/layer_search_test.cpp
  search/spiral_test.cpp)
target_link_libraries(search_tests PRIVATE si::search)

si_add_test(caric_tests
  caric/team_assignment_test.cpp
  caric/task_area_test.cpp
  caric/caric_test.cpp
  caric/caric_issue25_test.cpp
  caric/caric_team_ledger_test.cpp)
target_link_libraries(caric_tests PRIVATE si::caric)

# One mission of the `caric` strategy on the built-in towers (a few tens of seconds).
si_add_test(caric_mission_tests
  caric/caric_mission_test.cpp
  caric/caric_golden_test.cpp)
target_link_libraries(caric_mission_tests PRIVATE si::strategies)

si_add_test(bridge_tests
  bridge/bridge_test.cpp)
target_link_libraries(bridge_tests PRIVATE si::bridge)

si_add_test(strategies_tests
  strategies/registry_test.cpp
  strategies/waypoints_test.cpp)
target_link_libraries(strategies_tests PRIVATE si::strategies)

si_add_test(peers_tests
  peers/frontier_carve_test.cpp
  peers/frontier_test.cpp
  peers/racer_cells_test.cpp
  peers/sharing_test.cpp
  peers/peer_mission_test.cpp
  peers/surface_aim_test.cpp
  peers/free_space_search_test.cpp
  peers/takeoff_test.cpp)
target_link_libraries(peers_tests PRIVATE si::peers si::strategies)

si_add_test(routing_tests
  routing/tour_test.cpp)
target_link_libraries(routing_tests PRIVATE si::routing)

si_add_test(coverage_tests
  coverage/coverage_map_test.cpp
  coverage/frontier_probe_test.cpp
  coverage/mapping_route_test.cpp
  coverage/tour_split_test.cpp
  coverage/tour_update_test.cpp
  coverage/view_planning_test.cpp)
target_link_libraries(coverage_tests PRIVATE si::coverage)

# cyclops (the CDC 2023 winner as a peer): its lattice by hand, its config, a short towers mission.
si_add_test(cyclops_tests
  cyclops/lattice_test.cpp
  cyclops/cyclops_test.cpp
  cyclops/escape_test.cpp)
target_link_libraries(cyclops_tests PRIVATE si::cyclops si::strategies)

si_add_test(bench_tests
  bench/suite_test.cpp
  bench/report_test.cpp
  bench/safety_test.cpp
  bench/structures_test.cpp
  bench/trial_result_test.cpp)
target_link_libraries(bench_tests PRIVATE si::bench)

# The mission tier and the Slurm run: long, Release only. Not built where they are not run (the asan
# preset sets SI_BUILD_MISSION_TESTS=OFF: it runs the unit tier only).
if(SI_BUILD_MISSION_TESTS)
  # The caric strategy's fleet sizes and quality bar: five towers missions of 900 s (about 100 s).
  si_add_test(caric_fleet_tests
    caric/caric_fleet_test.cpp)
  target_link_libraries(caric_fleet_tests PRIVATE si::strategies)

  # The caric strategy under faults: four towers 2E3P 900 s missions (about a minute each).
  si_add_test(caric_fault_tests
    caric/caric_fault_test.cpp)
  target_link_libraries(caric_fault_tests PRIVATE si::strategies)

  # The coverage strategy's missions with their quality bars: towers 2E3P 900 s, cranes and hangar 180 s.
  si_add_test(coverage_mission_tests
    coverage/coverage_mission_test.cpp
    coverage/coverage_takeoff_test.cpp)
  target_link_libraries(coverage_mission_tests PRIVATE si::strategies)

  # Runs `bench --suite quick` with the real binary (about a minute on 2 cores).
  si_add_test(bench_quick_tests
    bench/bench_quick_test.cpp)
  target_compile_definitions(bench_quick_tests PRIVATE SI_CLI_PATH="$<TARGET_FILE:swarm-inspect>")
  add_dependencies(bench_quick_tests swarm-inspect)
  target_link_libraries(bench_quick_tests PRIVATE nlohmann_json::nlohmann_json)
  set_tests_properties(bench_quick_tests PROPERTIES TIMEOUT 400)

  # Every strategy of the table on the tiny wall world: clean, deterministic, a killed planner never
  # ticked again, ends still when it hears nothing (36 short missions, about 25 s of CPU).
  si_add_test(strategy_conformance_tests
    strategies/strategy_conformance_test.cpp)
  target_link_libraries(strategy_conformance_tests PRIVATE si::strategies)

  si_label_tests(mission caric_fleet_tests caric_fault_tests bench_quick_tests coverage_mission_tests
                 strategy_conformance_tests)

  # A slice of the safety and structures suites on three structures outside them (bench/safety_slice.yaml):
  # no collision, every survivor home or still, every vehicle away from its spawn, no planner error,
  # less the known failures of bench/safety_slice_known.txt. The claims it once checked ("coverage >
  # caric", ...) held on 30 of 30 of the old random structures; on the new ones none holds on all 30
  # (docs/bench-safety-issue25/structures.md), so none is asserted on each of three.
  add_test(NAME safety_slice_tests
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/safety_slice_test.sh $<TARGET_FILE:swarm-inspect>
                   ${CMAKE_CURRENT_SOURCE_DIR}/bench/safety_slice.yaml ${CMAKE_CURRENT_SOURCE_DIR}/bench/safety_slice_known.txt)
  set_tests_properties(safety_slice_tests PROPERTIES LABELS mission TIMEOUT 1500)

  # Every inspection strategy on the public CARIC sites (mbs 852.585 s, crane 180 s, 2E3P), from
  # $CARIC_DIR or ../shared/caric_mission; SKIPPED without them. One CTest entry per strategy, so that
  # ctest -j runs them side by side. Known failures: bench/caric_known_failures.inc.
  add_executable(caric_sites_tests bench/caric_sites_test.cpp)
  target_include_directories(caric_sites_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(caric_sites_tests PRIVATE si::bench GTest::gtest_main si_options)
  target_compile_definitions(caric_sites_tests PRIVATE SI_CARIC_MISSION_DIR="${PROJECT_SOURCE_DIR}/../shared/caric_mission")
  gtest_discover_tests(caric_sites_tests
    PROPERTIES LABELS caric TIMEOUT 1200 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

  # The quick suite through a real one-node Slurm cluster on 127.0.0.1 (scripts/slurm-local.sh; root and
  # Debian's slurm and munge packages, which scripts/install-deps.sh installs): sbatch, bench collect, and
  # the same report as the local run.
  add_test(NAME slurm_tests
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/slurm_test.sh $<TARGET_FILE:swarm-inspect> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_tests PROPERTIES LABELS slurm TIMEOUT 900)
endif()

# The web viewer in Debian's headless Chromium (viewer/tests/viewer.test.mjs): needs node, viewer/
# node_modules and viewer/dist (make build does both) and /usr/bin/chromium (scripts/install-deps.sh).
# Registered only when Node.js is new enough for the viewer's toolchain (scripts/node-check.sh), as the
# Makefile builds the viewer only then.
find_program(SI_NODE node)
execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/node-check.sh RESULT_VARIABLE SI_NODE_CHECK
                OUTPUT_VARIABLE SI_NODE_PROBLEM OUTPUT_STRIP_TRAILING_WHITESPACE)
if(SI_NODE AND SI_NODE_CHECK EQUAL 0)
  add_test(NAME viewer_tests
           COMMAND ${SI_NODE} ${PROJECT_SOURCE_DIR}/viewer/tests/viewer.test.mjs
                   --cli $<TARGET_FILE:swarm-inspect> --viewer ${PROJECT_SOURCE_DIR}/viewer/dist
                   --artifacts ${CMAKE_BINARY_DIR}/test-artifacts/viewer)
  set_tests_properties(viewer_tests PROPERTIES TIMEOUT 240)
  # The TypeScript replay reader in Node (through Vite) on a real replay and corrupted copies.
  add_test(NAME viewer_reader_tests
           COMMAND ${SI_NODE} ${PROJECT_SOURCE_DIR}/viewer/tests/replay.test.mjs --cli $<TARGET_FILE:swarm-inspect>)
  set_tests_properties(viewer_reader_tests PROPERTIES TIMEOUT 120)
  si_label_tests(browser viewer_tests viewer_reader_tests)
else()
  message(STATUS "viewer browser tests skipped: ${SI_NODE_PROBLEM}")
endif()

# The two commands on a plain Debian 12 (Node.js 18): a fake old node on PATH; install-deps and `make
# viewer` skip the viewer with one line and exit 0, a configure registers no browser test.
add_test(NAME old_node_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/old_node_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(old_node_tests PROPERTIES LABELS unit TIMEOUT 120)
