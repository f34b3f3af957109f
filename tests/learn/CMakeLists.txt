fuzzygait_add_test(test_learn
  SOURCES membership_test.cpp network_test.cpp training_test.cpp dataset_test.cpp engine_network_test.cpp
          benchmarks_test.cpp cli_learn_test.cpp cli_train_test.cpp batch_test.cpp
  LIBS fuzzygait_learn)
# batch_test.cpp tests the training internals (src/learn/batch.hpp and the headers beside it).
target_include_directories(test_learn PRIVATE ${PROJECT_SOURCE_DIR}/src/learn)
# Its own binary: it replaces the global operator new to count allocations.
fuzzygait_add_test(test_learn_allocation SOURCES allocation_test.cpp ../support/allocation_counter.cpp LIBS fuzzygait_learn)
add_dependencies(test_learn fuzzygait)
