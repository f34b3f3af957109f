cmake_minimum_required(VERSION 3.20)
project(fuzzygait VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FUZZYGAIT_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(FUZZYGAIT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(FUZZYGAIT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FUZZYGAIT_BUILD_BENCH "Build the Google Benchmark benchmarks" ON)
option(FUZZYGAIT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
option(FUZZYGAIT_LTO "Link-time optimization in optimized builds (not with sanitizers or fuzzing)" ON)

# A step crosses files at every joint (the gait's moves call the controller set, the legs' kinematics and the
# terrain): inlined across them, a crowd's frame takes 7-10 % less (bench_gait). Off where the tools need the
# plain objects: sanitizers, libFuzzer, debugging.
if(FUZZYGAIT_LTO AND NOT FUZZYGAIT_SANITIZE AND NOT FUZZYGAIT_FUZZ AND NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT fuzzygait_ipo_ok OUTPUT fuzzygait_ipo_why LANGUAGES C CXX)
  if(fuzzygait_ipo_ok)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "fuzzygait: no link-time optimization here (${fuzzygait_ipo_why})")
  endif()
endif()

include(cmake/warnings.cmake)

# Where the team's shared data lives (motion capture, reference tables); tests read it, never copy it.
set(FUZZYGAIT_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared data folder beside the checkout")

# One library per layer (DESIGN.md); a layer joins the build when its folder has a CMakeLists.txt.
set(FUZZYGAIT_LAYERS fuzzy body world gait motion learn training render capi)
foreach(layer IN LISTS FUZZYGAIT_LAYERS)
  if(EXISTS "${CMAKE_SOURCE_DIR}/src/${layer}/CMakeLists.txt")
    add_subdirectory(src/${layer})
  endif()
endforeach()

add_subdirectory(apps/cli)
if(EXISTS "${CMAKE_SOURCE_DIR}/apps/viewer/CMakeLists.txt")
  add_subdirectory(apps/viewer)
endif()
add_subdirectory(examples)
add_subdirectory(python)
include(cmake/install.cmake)

if(FUZZYGAIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FUZZYGAIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FUZZYGAIT_FUZZ)
  add_subdirectory(fuzz)
endif()
