# fuzzygait-viewer: Dear ImGui (Debian's libimgui-dev, which ships the glfw and opengl3 backends in
# libimgui.a), GLFW and OpenGL 3. The model (no window) is a library of its own so tests can drive it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_package(OpenGL REQUIRED)
# imgui.pc requires stb (libstb-dev): its font atlas packer lives in libstb.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(fuzzygait_viewer_model STATIC viewer_model.cpp)
target_include_directories(fuzzygait_viewer_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fuzzygait_viewer_model PUBLIC fuzzygait_gait fuzzygait_render fuzzygait_fuzzy fuzzygait_world)
fuzzygait_target_defaults(fuzzygait_viewer_model)

add_executable(fuzzygait-viewer main.cpp scene_window.cpp view3d_window.cpp controls_window.cpp membership_editor.cpp joint_plots.cpp
                                screenshot.cpp)
# imgui's headers are third-party: included as system headers so our strict warnings do not apply to them.
target_include_directories(fuzzygait-viewer SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS} ${CLI11_INCLUDE_DIR})
target_link_libraries(fuzzygait-viewer PRIVATE fuzzygait_viewer_model PkgConfig::IMGUI PkgConfig::GLFW OpenGL::GL
                                               ${CMAKE_DL_LIBS})
fuzzygait_target_defaults(fuzzygait-viewer)
install(TARGETS fuzzygait-viewer RUNTIME DESTINATION bin)
