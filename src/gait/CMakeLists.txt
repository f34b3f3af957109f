# gait uses motion for the 3D body's skeleton (motion::skeleton_layout, forward kinematics), which a crowd poses.
find_package(nlohmann_json 3 REQUIRED)
fuzzygait_add_layer(gait DEPENDS fuzzy body world motion LIBS nlohmann_json::nlohmann_json)

# The shipped controller sets (data/controllers/*), compiled in: `fuzzygait walk` needs no data folder.
set(controller_data "${PROJECT_SOURCE_DIR}/data/controllers")
file(GLOB controller_files CONFIGURE_DEPENDS "${controller_data}/*/*.fll" "${controller_data}/*/style.json")
set(builtin_cpp "${CMAKE_CURRENT_BINARY_DIR}/builtin_controllers.cpp")
add_custom_command(
  OUTPUT "${builtin_cpp}"
  COMMAND ${CMAKE_COMMAND} -DDATA=${controller_data} -DOUT=${builtin_cpp}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_controllers.cmake"
  DEPENDS ${controller_files} "${CMAKE_CURRENT_SOURCE_DIR}/embed_controllers.cmake"
  COMMENT "Embedding the shipped controller sets")
target_sources(fuzzygait_gait PRIVATE "${builtin_cpp}")
