fuzzygait_add_test(test_training SOURCES speed_sweep_test.cpp fit_style_test.cpp train_captures_test.cpp leave_one_out_test.cpp LIBS fuzzygait_training)
# fit_style_test and train_captures_test run `fuzzygait fit-style` and `fuzzygait train`.
add_dependencies(test_training fuzzygait)
