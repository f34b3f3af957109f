fuzzygait_add_test(test_fuzzy
  SOURCES datasets_test.cpp fll_reader_test.cpp fll_round_trip_test.cpp fll_over_test.cpp oracle_test.cpp controller_test.cpp
          exact_test.cpp cli_test.cpp fast_path_test.cpp sugeno_path_test.cpp minmax_test.cpp rows_test.cpp fis_test.cpp
          fcl_test.cpp c_code_test.cpp
  LIBS fuzzygait_fuzzy)
# rows_test.cpp runs every compiled version of the block loops (src/fuzzy/sugeno_rows.hpp).
target_include_directories(test_fuzzy PRIVATE ${PROJECT_SOURCE_DIR}/src/fuzzy)
# Its own binary: it replaces the global operator new to count allocations.
fuzzygait_add_test(test_fuzzy_allocation SOURCES allocation_test.cpp ../support/allocation_counter.cpp
  LIBS fuzzygait_fuzzy)
