fuzzygait_add_test(test_gait
  SOURCES controller_set_test.cpp style_controller_test.cpp footstep_planner_test.cpp character_test.cpp walk_matrix_test.cpp winter_test.cpp stairs_timing_test.cpp
          start_pose_test.cpp start_x_test.cpp walk_cli_test.cpp trained_walk_test.cpp pre_swing_test.cpp heel_strike_test.cpp pelvis_pace_test.cpp time_step_test.cpp tempo_test.cpp pelvis_height_test.cpp initiation_test.cpp step_points_test.cpp walk3d_files_test.cpp walk3d_style_test.cpp frontal_test.cpp ../support/allocation_counter.cpp
  LIBS fuzzygait_gait fuzzygait_motion)
# trained_walk_test runs `fuzzygait train`.
add_dependencies(test_gait fuzzygait)
fuzzygait_add_test(test_gait_crowd SOURCES crowd_test.cpp crowd3d_test.cpp crowd_speed_source_test.cpp ../support/allocation_counter.cpp LIBS fuzzygait_gait)
fuzzygait_add_test(test_gait_speed SOURCES speed_curve_test.cpp LIBS fuzzygait_gait)
fuzzygait_add_test(test_gait_knee SOURCES swing_knee_test.cpp LIBS fuzzygait_gait fuzzygait_motion)
# A probe beyond the matrix (run by hand; docs/benchmarks.md reports what it finds).
add_executable(walk_probe walk_probe.cpp)
target_link_libraries(walk_probe PRIVATE fuzzygait_gait fuzzygait_motion)
fuzzygait_target_defaults(walk_probe)
set_target_properties(walk_probe PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
# Walks along scene paths through the command line, judged from their files.
fuzzygait_add_test(test_gait_paths SOURCES path_walk_test.cpp LIBS fuzzygait_world)
add_dependencies(test_gait_paths fuzzygait)
