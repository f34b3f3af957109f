find_package(nlohmann_json 3 REQUIRED)
# motion reads body and world headers; it links their libraries once they exist in the tree.
set(motion_depends)
foreach(layer body world)
  if(TARGET fuzzygait_${layer})
    list(APPEND motion_depends ${layer})
  endif()
endforeach()
fuzzygait_add_layer(motion DEPENDS ${motion_depends} LIBS nlohmann_json::nlohmann_json)
