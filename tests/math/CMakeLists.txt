fuzzygait_add_test(test_math SOURCES sincos_test.cpp atan2_test.cpp LIBS fuzzygait_body)
