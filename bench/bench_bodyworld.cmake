# Per-frame body and world queries: leg forward kinematics, two-link IK, terrain height and signed distance.
add_executable(bench_bodyworld ${CMAKE_CURRENT_LIST_DIR}/bench_bodyworld.cpp)
target_link_libraries(bench_bodyworld PRIVATE fuzzygait_body fuzzygait_world benchmark::benchmark benchmark::benchmark_main)
fuzzygait_target_defaults(bench_bodyworld)
