find_package(GTest REQUIRED)
include(GoogleTest)

# fuzzygait_add_test(name SOURCES... LIBS...): one GoogleTest executable, its tests discovered by CTest.
function(fuzzygait_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FUZZYGAIT_SHARED_DIR="${FUZZYGAIT_SHARED_DIR}"
    FUZZYGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FUZZYGAIT_CLI="$<TARGET_FILE:fuzzygait>")
  fuzzygait_target_defaults(${name})
  # The tests' own code gains nothing from link-time optimization, and GCC 12 reads false -Wstringop-overread
  # into libstdc++'s string concatenation when it inlines them there. The libraries they test keep it.
  set_target_properties(${name} PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Tests mirror src/: each folder with a CMakeLists.txt joins.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
