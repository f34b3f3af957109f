# libFuzzer targets for the readers of user files. Configure a separate build
# folder with clang:  cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
#                           -DFUZZYGAIT_FUZZ=ON -DFUZZYGAIT_BUILD_TESTS=OFF -DFUZZYGAIT_BUILD_BENCH=OFF
# then fuzz/run.sh runs each target over its seed corpus (fuzz/corpus/<target>/).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FUZZYGAIT_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# The readers under test carry coverage instrumentation and both sanitizers, so a finding is an
# out-of-bounds access, a leak or undefined behaviour, not only a crash.
set(fuzz_instrument -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
foreach(layer IN LISTS FUZZYGAIT_LAYERS)
  if(TARGET fuzzygait_${layer})
    target_compile_options(fuzzygait_${layer} PRIVATE ${fuzz_instrument})
  endif()
endforeach()

# fuzzygait_add_fuzzer(name LIBS...): fuzz/<name>.cpp linked with libFuzzer's main.
function(fuzzygait_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${fuzz_instrument})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  fuzzygait_target_defaults(${name})
endfunction()

fuzzygait_add_fuzzer(fuzz_fll LIBS fuzzygait_fuzzy fuzzygait_gait)
fuzzygait_add_fuzzer(fuzz_expression LIBS fuzzygait_fuzzy)
# The expression compiler is private to the fuzzy layer (src/fuzzy/expression.hpp).
target_include_directories(fuzz_expression PRIVATE ${PROJECT_SOURCE_DIR}/src/fuzzy)
fuzzygait_add_fuzzer(fuzz_bvh LIBS fuzzygait_motion)
fuzzygait_add_fuzzer(fuzz_scene LIBS fuzzygait_world)
fuzzygait_add_fuzzer(fuzz_speed_groups LIBS fuzzygait_motion)
fuzzygait_add_fuzzer(fuzz_fis LIBS fuzzygait_fuzzy)
fuzzygait_add_fuzzer(fuzz_fcl LIBS fuzzygait_fuzzy)
fuzzygait_add_fuzzer(fuzz_body_json LIBS fuzzygait_motion)
fuzzygait_add_fuzzer(fuzz_motion3d_csv LIBS fuzzygait_motion)
fuzzygait_add_fuzzer(fuzz_ground_obj LIBS fuzzygait_motion)

add_custom_target(fuzzers DEPENDS fuzz_fll fuzz_expression fuzz_bvh fuzz_scene fuzz_speed_groups fuzz_fis fuzz_fcl
                          fuzz_body_json fuzz_motion3d_csv fuzz_ground_obj)
