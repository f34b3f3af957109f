# bench_gait: one character step (fuzzygait, and the same gait on fuzzylite engines) and crowd frames.
# Every bench/bench_gait*.cpp joins. fuzzylite (GPL) is linked here only, as the benchmark peer; without
# it the target builds without character_step/fuzzylite.
file(GLOB bench_gait_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/bench_gait*.cpp")
add_executable(bench_gait ${bench_gait_sources})
target_link_libraries(bench_gait PRIVATE fuzzygait_gait benchmark::benchmark benchmark::benchmark_main)
fuzzygait_target_defaults(bench_gait)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FUZZYLITE_GAIT IMPORTED_TARGET fuzzylite)
endif()
if(TARGET PkgConfig::FUZZYLITE_GAIT)
  target_link_libraries(bench_gait PRIVATE PkgConfig::FUZZYLITE_GAIT)
  target_compile_definitions(bench_gait PRIVATE FUZZYGAIT_HAVE_FUZZYLITE=1
                                                FUZZYGAIT_CONTROLLERS_DIR="${PROJECT_SOURCE_DIR}/data/controllers")
  # fuzzylite's headers are not clean under our warnings (see bench_fuzzy.cmake).
  set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/bench_gait_fuzzylite.cpp PROPERTIES COMPILE_OPTIONS
    "-Wno-conversion;-Wno-shadow;-Wno-pedantic;-Wno-unused-parameter;-Wno-restrict;-Wno-deprecated-declarations")
else()
  message(STATUS "fuzzylite (libfuzzylite-dev) not found: bench_gait is built without character_step/fuzzylite")
endif()
