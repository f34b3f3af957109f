# C programs that use fuzzygait through its C API, as an engine plugin would; the tests run them.
add_executable(crowd_walk crowd_walk.c)
target_link_libraries(crowd_walk PRIVATE fuzzygait_shared)
set_target_properties(crowd_walk PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(crowd_walk PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
if(FUZZYGAIT_WERROR)
  target_compile_options(crowd_walk PRIVATE -Werror)
endif()
