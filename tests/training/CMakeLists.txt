fuzzygait_add_test(test_training SOURCES speed_sweep_test.cpp fit_style_test.cpp LIBS fuzzygait_training)
# fit_style_test runs `fuzzygait fit-style`.
add_dependencies(test_training fuzzygait)
