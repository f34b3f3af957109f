fuzzygait_add_test(test_world
  SOURCES terrain_test.cpp terrain_geometry_test.cpp scene_json_test.cpp scene_json_limits_test.cpp
          terrain_spec_test.cpp terrain_fuzz_test.cpp example_scenes_test.cpp terrain_lookup_test.cpp path_test.cpp
          ../support/allocation_counter.cpp
  LIBS fuzzygait_world)
