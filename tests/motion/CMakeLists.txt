file(GLOB motion_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
fuzzygait_add_test(test_motion SOURCES ${motion_test_sources} LIBS fuzzygait_motion)
fuzzygait_add_test(test_gltf SOURCES test_gltf_writer.cpp LIBS fuzzygait_motion)  # artist: the glTF writer
