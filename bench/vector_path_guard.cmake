# vector_path_guard: the many-rows paths (fuzzy evaluate_rows, learn's all-rows evaluation) at least 2x their
# one-row paths per row, in this build; a test, so the test command fails when a build option undoes them.
if(TARGET fuzzygait_learn AND FUZZYGAIT_BUILD_TESTS)
  add_executable(vector_path_guard ${CMAKE_CURRENT_LIST_DIR}/vector_path_guard.cpp)
  target_link_libraries(vector_path_guard PRIVATE fuzzygait_learn fuzzygait_fuzzy)
  target_include_directories(vector_path_guard PRIVATE ${PROJECT_SOURCE_DIR}/src/learn)
  fuzzygait_target_defaults(vector_path_guard)
  add_test(NAME vector_path_guard
           COMMAND vector_path_guard /usr/share/doc/fuzzylite/examples ${PROJECT_SOURCE_DIR})
  # Alone on the machine: a ratio of timings is steadier without the suite's other processes beside it.
  set_tests_properties(vector_path_guard PROPERTIES RUN_SERIAL TRUE)
endif()
