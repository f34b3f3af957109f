# bench_motion: reading a capture (BVH parse, forward kinematics, sagittal extraction), the walk's metrics,
# and writing motion.csv / motion.bvh. Reads ../shared/mocap at run time (not part of the product).
add_executable(bench_motion ${CMAKE_CURRENT_LIST_DIR}/bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE fuzzygait_motion benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bench_motion PRIVATE FUZZYGAIT_SHARED_DIR="${FUZZYGAIT_SHARED_DIR}")
fuzzygait_target_defaults(bench_motion)
