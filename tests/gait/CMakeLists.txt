fuzzygait_add_test(test_gait_crowd SOURCES crowd_test.cpp crowd_speed_source_test.cpp ../support/allocation_counter.cpp LIBS fuzzygait_gait)
