// fuzzygait-viewer: the character walking on its terrain, its controllers editable live (Dear ImGui,
// GLFW, OpenGL 3). `--screenshot FILE.png --frames N` draws N frames and saves the last one (for tests
// under Xvfb), advancing the walk by exactly 1/60 s per frame so the picture does not depend on speed.
#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "fuzzygait/world/scene_json.hpp"
#include "screenshot.hpp"
#include "ui.hpp"
#include "viewer_model.hpp"

namespace {

using namespace fuzzygait;

struct Options {
  std::string controllers = "default";
  std::string terrain = "flat";
  std::string scene;
  double height_m = 1.75;
  double step_m = 0.0;
  double tempo = 0.0;
  double speed = 0.0;
  int steps = 10;
  std::string screenshot;
  int frames = 60;
  int width_px = 1280;
  int height_px = 800;
};

// flat | slope:DEG | stairs:RISE:RUN:COUNT, as `fuzzygait walk --terrain` takes them.
std::optional<viewer::TerrainChoice> parse_terrain(const std::string& spec) {
  viewer::TerrainChoice choice;
  if (spec == "flat") return choice;
  if (std::sscanf(spec.c_str(), "slope:%lf", &choice.slope_deg) == 1) {
    choice.kind = viewer::TerrainKind::kSlope;
    return choice;
  }
  if (std::sscanf(spec.c_str(), "stairs:%lf:%lf:%d", &choice.rise_m, &choice.run_m, &choice.count) == 3) {
    choice.kind = viewer::TerrainKind::kStairs;
    return choice;
  }
  return std::nullopt;
}

void glfw_error(int code, const char* message) { std::fprintf(stderr, "fuzzygait-viewer: GLFW %d: %s\n", code, message); }

int run(const Options& o, viewer::ViewerModel& model) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    std::cerr << "fuzzygait-viewer: cannot open a display (set DISPLAY, or run under xvfb-run)\n";
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, o.screenshot.empty() ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(o.width_px, o.height_px, "fuzzygait viewer", nullptr, nullptr);
  if (!window) {
    std::cerr << "fuzzygait-viewer: cannot create an OpenGL 3.3 window\n";
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(o.screenshot.empty() ? 1 : 0);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; leave no imgui.ini behind
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  viewer::UiState ui;
  int status = 0;
  for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    model.advance(o.screenshot.empty() ? ImGui::GetIO().DeltaTime : 1.0 / 60.0);
    const auto layout = viewer::layout_for(ImGui::GetIO().DisplaySize);
    viewer::draw_scene_window(model, layout.scene);
    viewer::draw_view3d_window(model, ui, layout.view3d);
    viewer::draw_controls_window(model, ui, layout.controls);
    viewer::draw_membership_editor(model, ui, layout.editor);
    viewer::draw_joint_plots(model, layout.plots);
    ImGui::Render();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    glViewport(0, 0, width, height);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!o.screenshot.empty() && frame + 1 >= o.frames) {
      const std::string error = viewer::save_framebuffer_png(width, height, o.screenshot);
      if (!error.empty()) {
        std::cerr << "fuzzygait-viewer: " << error << "\n";
        status = 1;
      } else {
        std::cout << "wrote " << o.screenshot << " (" << width << "x" << height << ", frame " << frame + 1 << ")\n";
      }
      break;
    }
    glfwSwapBuffers(window);
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fuzzygait-viewer: a walk driven by fuzzy controllers, editable live"};
  Options o;
  app.add_option("--controllers", o.controllers, "A built-in set (default, light, heavy) or a folder of FLL files");
  auto* terrain_option = app.add_option("--terrain", o.terrain, "flat | slope:DEG | stairs:RISE:RUN:COUNT");
  app.add_option("--scene", o.scene, "A scene JSON file (docs/scenes.md), its path included (instead of --terrain)")
      ->excludes(terrain_option);
  app.add_option("--height", o.height_m, "Body height in metres")->check(CLI::Range(1.0, 2.5));
  app.add_option("--step", o.step_m, "Step length in metres (0: the style's)")->check(CLI::Range(0.0, 1.5));
  app.add_option("--tempo", o.tempo, "Steps per minute (0: the style's)")->check(CLI::Range(0.0, 250.0));
  app.add_option("--speed", o.speed, "Walking speed in m/s (0: from step and tempo); the set chooses the step")
      ->check(CLI::Number & CLI::Range(0.0, 3.0));
  app.add_option("--steps", o.steps, "Steps to simulate and loop")->check(CLI::Range(2, 200));
  app.add_option("--screenshot", o.screenshot, "Draw --frames frames offscreen, save the last as FILE.png, exit");
  app.add_option("--frames", o.frames, "Frames to draw before the screenshot")->check(CLI::Range(1, 100000));
  app.add_option("--width", o.width_px, "Window width in pixels")->check(CLI::Range(640, 7680));
  app.add_option("--window-height", o.height_px, "Window height in pixels")->check(CLI::Range(480, 4320));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // The project's convention (apps/cli): a nonsense argument exits 2.
    std::cerr << "fuzzygait-viewer: " << e.what() << "\n(run with --help for usage)\n";
    return 2;
  }
  const auto terrain = parse_terrain(o.terrain);
  if (!terrain) {
    std::cerr << "fuzzygait-viewer: --terrain " << o.terrain << ": expected flat, slope:DEG or stairs:RISE:RUN:COUNT\n";
    return 2;
  }
  viewer::TerrainChoice choice = *terrain;
  if (!o.scene.empty()) {
    auto scene = world::read_scene_file(o.scene);
    if (!scene) {
      std::cerr << to_string(scene.errors());
      return 1;
    }
    choice.kind = viewer::TerrainKind::kScene;
    choice.scene = std::move(scene).value();
    choice.scene_name = std::filesystem::path(o.scene).filename().string();
  }
  auto controllers = viewer::read_controller_descriptions(o.controllers);
  if (!controllers) {
    std::cerr << to_string(controllers.errors());
    return 1;
  }
  viewer::WalkChoice walk;
  walk.terrain = choice;
  walk.height_m = o.height_m;
  walk.step_length_m = o.step_m;
  walk.tempo_steps_per_min = o.tempo;
  walk.speed_m_per_s = o.speed;
  walk.steps = o.steps;
  auto model = viewer::ViewerModel::create(std::move(controllers).value(), walk);
  if (!model) {
    std::cerr << to_string(model.errors());
    return 1;
  }
  return run(o, model.value());
}
