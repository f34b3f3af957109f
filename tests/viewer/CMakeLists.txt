# The viewer: its model headless, and the real binary under Xvfb (skipped where xvfb-run is missing).
if(TARGET fuzzygait-viewer)
  fuzzygait_add_test(test_viewer SOURCES test_viewer_model.cpp test_viewer_screenshot.cpp
                     LIBS fuzzygait_viewer_model)
  target_compile_definitions(test_viewer PRIVATE FUZZYGAIT_VIEWER="$<TARGET_FILE:fuzzygait-viewer>")
  add_dependencies(test_viewer fuzzygait-viewer)
endif()
