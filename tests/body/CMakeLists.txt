fuzzygait_add_test(test_body
  SOURCES anthropometry_test.cpp joint_limits_test.cpp kinematics_test.cpp inverse_kinematics_test.cpp reach_test.cpp
          sincos_pair_test.cpp
          ../support/allocation_counter.cpp
  LIBS fuzzygait_body)
