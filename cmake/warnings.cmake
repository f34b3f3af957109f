# Strict warnings for every project target; fuzzygait_target_defaults() applies them.
function(fuzzygait_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string at -O3 (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(FUZZYGAIT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(FUZZYGAIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# fuzzygait_add_layer(name DEPENDS other layers...): a static library from every .cpp in the folder.
function(fuzzygait_add_layer name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  add_library(fuzzygait_${name} STATIC ${sources})
  add_library(fuzzygait::${name} ALIAS fuzzygait_${name})
  target_include_directories(fuzzygait_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  set_target_properties(fuzzygait_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(dep IN LISTS ARG_DEPENDS)
    target_link_libraries(fuzzygait_${name} PUBLIC fuzzygait_${dep})
  endforeach()
  if(ARG_LIBS)
    target_link_libraries(fuzzygait_${name} PUBLIC ${ARG_LIBS})
  endif()
  fuzzygait_target_defaults(fuzzygait_${name})
  # The installed archives keep machine code beside GCC's LTO bytecode, so that a project built with another
  # compiler (or without LTO) links them too.
  if(CMAKE_INTERPROCEDURAL_OPTIMIZATION AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(fuzzygait_${name} PRIVATE -ffat-lto-objects)
  endif()
endfunction()
