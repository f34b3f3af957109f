# fuzzygait's compiled controller against fuzzylite 6 on the same FLL files (the only target that links
# fuzzylite, which is GPL: a benchmark peer, never part of the library or the command line).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FUZZYLITE IMPORTED_TARGET fuzzylite)
endif()
if(TARGET PkgConfig::FUZZYLITE)
  add_executable(bench_fuzzy ${CMAKE_CURRENT_LIST_DIR}/bench_fuzzy.cpp ${CMAKE_CURRENT_LIST_DIR}/bench_fuzzy_handwritten.cpp)
  target_link_libraries(bench_fuzzy PRIVATE fuzzygait_fuzzy PkgConfig::FUZZYLITE benchmark::benchmark)
  target_compile_definitions(bench_fuzzy PRIVATE FUZZYLITE_EXAMPLES="/usr/share/doc/fuzzylite/examples"
                                                 FUZZYGAIT_CONTROLLERS="${PROJECT_SOURCE_DIR}/data/controllers/default")
  fuzzygait_target_defaults(bench_fuzzy)
  # fuzzylite's headers are not clean under our warnings.
  target_compile_options(bench_fuzzy PRIVATE -Wno-conversion -Wno-shadow -Wno-pedantic -Wno-unused-parameter
                                             -Wno-deprecated-declarations)
else()
  message(STATUS "fuzzylite (libfuzzylite-dev) not found: bench_fuzzy is not built")
endif()
