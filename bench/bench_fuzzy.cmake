# fuzzygait's compiled controller against fuzzylite 6 on the same FLL files (the only target that links
# fuzzylite, which is GPL: a benchmark peer, never part of the library or the command line).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FUZZYLITE IMPORTED_TARGET fuzzylite)
endif()
if(TARGET PkgConfig::FUZZYLITE)
  # compiled_c/<stem>: `fuzzygait fuzzy compile` run by the build on the engines handwritten/<stem> covers, two
  # sampled Mamdani engines (the general path; SimpleDimmer at its file's resolution, 200) and the walk's
  # controllers, the C built with the build's own optimization (bench_fuzzy_compiled.hpp).
  set(fuzzylite_examples /usr/share/doc/fuzzylite/examples)
  set(compiled_c_dir ${CMAKE_CURRENT_BINARY_DIR}/compiled_c)
  set(compiled_c_subjects
      ObstacleAvoidance ${fuzzylite_examples}/takagi-sugeno/ObstacleAvoidance.fll
      approximation ${fuzzylite_examples}/takagi-sugeno/approximation.fll
      linear_tip_calculator ${fuzzylite_examples}/takagi-sugeno/octave/linear_tip_calculator.fll
      SimpleDimmer ${fuzzylite_examples}/mamdani/SimpleDimmer.fll
      tipper ${fuzzylite_examples}/hybrid/tipper.fll
      hip_swing ${PROJECT_SOURCE_DIR}/data/controllers/default/hip_swing.fll
      knee_lift ${PROJECT_SOURCE_DIR}/data/controllers/default/knee_lift.fll)
  set(compiled_c_sources "")
  set(compiled_c_table "")
  while(compiled_c_subjects)
    list(POP_FRONT compiled_c_subjects stem fll)
    if(NOT EXISTS ${fll})
      continue()
    endif()
    add_custom_command(OUTPUT ${compiled_c_dir}/${stem}.c
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${compiled_c_dir}
                       COMMAND fuzzygait fuzzy compile ${fll} --out ${compiled_c_dir}/${stem}.c --prefix compiled_${stem}
                       DEPENDS fuzzygait ${fll}
                       COMMENT "fuzzy compile ${stem}" VERBATIM)
    list(APPEND compiled_c_sources ${compiled_c_dir}/${stem}.c)
    string(APPEND compiled_c_table "FUZZYGAIT_COMPILED_C(${stem}, \"${fll}\")\n")
  endwhile()
  file(CONFIGURE OUTPUT ${compiled_c_dir}/compiled_c_table.inc CONTENT "${compiled_c_table}")
  add_library(bench_fuzzy_compiled_c STATIC ${compiled_c_sources})
  set_target_properties(bench_fuzzy_compiled_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(bench_fuzzy_compiled_c PRIVATE -Wall -Wextra)
  target_link_libraries(bench_fuzzy_compiled_c PUBLIC m)

  add_executable(bench_fuzzy ${CMAKE_CURRENT_LIST_DIR}/bench_fuzzy.cpp ${CMAKE_CURRENT_LIST_DIR}/bench_fuzzy_handwritten.cpp
                             ${CMAKE_CURRENT_LIST_DIR}/bench_fuzzy_compiled.cpp)
  target_include_directories(bench_fuzzy PRIVATE ${compiled_c_dir})
  target_link_libraries(bench_fuzzy PRIVATE fuzzygait_fuzzy PkgConfig::FUZZYLITE benchmark::benchmark bench_fuzzy_compiled_c)
  target_compile_definitions(bench_fuzzy PRIVATE FUZZYLITE_EXAMPLES="/usr/share/doc/fuzzylite/examples"
                                                 FUZZYGAIT_CONTROLLERS="${PROJECT_SOURCE_DIR}/data/controllers/default")
  fuzzygait_target_defaults(bench_fuzzy)
  # fuzzylite's headers are not clean under our warnings.
  target_compile_options(bench_fuzzy PRIVATE -Wno-conversion -Wno-shadow -Wno-pedantic -Wno-unused-parameter
                                             -Wno-deprecated-declarations)
else()
  message(STATUS "fuzzylite (libfuzzylite-dev) not found: bench_fuzzy is not built")
endif()
