file(GLOB motion_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
fuzzygait_add_test(test_motion SOURCES ${motion_test_sources} LIBS fuzzygait_motion)
