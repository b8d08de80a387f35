# libFuzzer targets, one per parser (built by the `asan` preset; `make fuzz` runs them). Each
# target is fuzz_<name>, built from <name>.cpp; make_seeds writes the generated seed corpora.
set(SI_FUZZ_TARGETS stl obj pcd box_yaml launch_xml world_xml scenario_yaml caric_config coverage_config faults_yaml
                    replay number_list cyclops_config peer_config waypoint_plan suite_yaml)

add_custom_target(si_fuzz)

add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE si::sim si_options)
si_no_pch(make_seeds)
# The seed world is the simulator tests' inline wall world (tests/sim/test_worlds.h).
target_include_directories(make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(si_fuzz make_seeds)

foreach(name IN LISTS SI_FUZZ_TARGETS)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE si::bench si::caric si::coverage si::cyclops si::peers si::strategies si::sim
                                               si_options)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  si_no_pch(fuzz_${name})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(si_fuzz fuzz_${name})
  # Every input a fuzzer once failed on, replayed once (no fuzzing): the regression check.
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(EXISTS ${regressions})
    add_test(NAME fuzz_${name}_regressions COMMAND fuzz_${name} -runs=0 ${regressions})
    set_tests_properties(fuzz_${name}_regressions PROPERTIES LABELS fuzz)
  endif()
endforeach()

file(WRITE ${CMAKE_BINARY_DIR}/fuzz-targets.txt "${SI_FUZZ_TARGETS}")
