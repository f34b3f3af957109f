fuzzygait_add_test(test_capi SOURCES capi_test.cpp pose3d_test.cpp start_x_test.cpp speed_test.cpp ../support/allocation_counter.cpp LIBS fuzzygait_capi)

# The C example, run as a plugin would run it: it must walk the whole crowd, on one thread and on three.
add_test(NAME capi.crowd_walk_example COMMAND crowd_walk 60 120 1)
set_tests_properties(capi.crowd_walk_example PROPERTIES PASS_REGULAR_EXPRESSION "walked: 60 of 60")
add_test(NAME capi.crowd_walk_example_threads COMMAND crowd_walk 30 90 3)
set_tests_properties(capi.crowd_walk_example_threads PROPERTIES PASS_REGULAR_EXPRESSION "walked: 30 of 30")
add_test(NAME capi.crowd_walk_example_usage COMMAND crowd_walk many)
set_tests_properties(capi.crowd_walk_example_usage PROPERTIES PASS_REGULAR_EXPRESSION "usage: crowd_walk \\[characters")

# Another project builds against the installed package: install to a temporary prefix, then configure,
# build and run a consumer that says find_package(fuzzygait). A sanitized fuzzygait needs a sanitized consumer.
set(consumer_flags "")
if(FUZZYGAIT_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME capi.find_package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_test
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR}
          -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DFLAGS=${consumer_flags}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(capi.find_package_consumer PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "consumer: C API walked [0-9]+ steps; C\\+\\+ gait walked [0-9]+ steps")

# The shared library's symbol table is the header's declarations, nothing more.
add_test(NAME capi.exports_only_the_c_api
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:fuzzygait_shared>
          -DHEADER=${PROJECT_SOURCE_DIR}/include/fuzzygait/fuzzygait.h -DNM=${CMAKE_NM}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/exports_test.cmake)
set_tests_properties(capi.exports_only_the_c_api PROPERTIES PASS_REGULAR_EXPRESSION "exports: [0-9]+ fg_ functions")
