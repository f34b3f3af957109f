fuzzygait_add_layer(fuzzy)
# GCC 12 at -O3 reports false -Wrestrict errors inside std::string's operator+ (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(fuzzygait_fuzzy PRIVATE -Wno-restrict)
endif()
