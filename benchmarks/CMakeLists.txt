add_executable(ray_caster_bench ray_caster_bench.cpp)
target_link_libraries(ray_caster_bench PRIVATE si::scenario benchmark::benchmark TBB::tbb si_options)

add_executable(mission_bench mission_bench.cpp)
target_link_libraries(mission_bench PRIVATE si::strategies benchmark::benchmark si_options)

add_executable(map_bench map_bench.cpp)
target_link_libraries(map_bench PRIVATE si::map si::sim benchmark::benchmark si_options)
