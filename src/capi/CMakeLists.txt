# The C API (include/fuzzygait/fuzzygait.h): a static library for C++ projects and libfuzzygait.so for engine
# plugins, which carries the runtime layers inside it and exports only the fg_* functions.
file(GLOB capi_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(fuzzygait_capi_objects OBJECT ${capi_sources})
target_link_libraries(fuzzygait_capi_objects PUBLIC fuzzygait_gait)
target_compile_definitions(fuzzygait_capi_objects PRIVATE FUZZYGAIT_VERSION="${PROJECT_VERSION}")
set_target_properties(fuzzygait_capi_objects PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                        VISIBILITY_INLINES_HIDDEN ON)
fuzzygait_target_defaults(fuzzygait_capi_objects)

add_library(fuzzygait_capi STATIC $<TARGET_OBJECTS:fuzzygait_capi_objects>)
add_library(fuzzygait::capi ALIAS fuzzygait_capi)
target_link_libraries(fuzzygait_capi PUBLIC fuzzygait_gait)
target_include_directories(fuzzygait_capi PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)

add_library(fuzzygait_shared SHARED $<TARGET_OBJECTS:fuzzygait_capi_objects>)
add_library(fuzzygait::fuzzygait ALIAS fuzzygait_shared)
target_link_libraries(fuzzygait_shared PRIVATE fuzzygait_gait)
target_include_directories(fuzzygait_shared PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# The layers' own symbols stay inside the .so, so a plugin's C++ cannot clash with them.
target_link_options(fuzzygait_shared PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined"
                    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
set_property(TARGET fuzzygait_shared APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
set_target_properties(fuzzygait_shared PROPERTIES OUTPUT_NAME fuzzygait VERSION ${PROJECT_VERSION}
                                                  SOVERSION ${PROJECT_VERSION_MAJOR})
