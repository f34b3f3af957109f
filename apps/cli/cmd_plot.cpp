// `fuzzygait plot curves DIR --out FILE` and `fuzzygait plot controller FILE.fll --out FILE`.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/controller_file.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/render/controller_plots.hpp"
#include "fuzzygait/render/gait_plots.hpp"
#include "fuzzygait/render/walk_folder.hpp"

namespace fuzzygait::cli {
namespace {

namespace fs = std::filesystem;

void require_image_name(const fs::path& out) {
  if (!render::image_format_for(out)) throw UsageError("--out " + out.string() + ": expected a .png or .svg file name");
}

void save(const render::Figure& figure, const fs::path& out) {
  const std::string error = render::save_figure(figure, out);
  if (!error.empty()) throw UsageError(error);
  std::cout << "wrote " << out.string() << "\n";
}

void require_walk_folder(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw UsageError(folder.string() + ": no such folder (expected a walk's --out folder)");
  if (!fs::exists(folder / "motion.csv"))
    throw UsageError(folder.string() + ": no motion.csv (expected the folder `fuzzygait walk --out` wrote)");
}

void plot_curves(const fs::path& folder, const fs::path& out) {
  require_walk_folder(folder);
  require_image_name(out);
  auto walk = render::read_walk_folder(folder);
  if (!walk.ok()) throw InputError(walk.errors());
  const auto curves = render::stride_curves(walk->clip);
  if (!curves.left && !curves.right)
    throw InputError(Diagnostics{{(folder / "motion.csv").string(), 0, 0,
                                  "no complete stride in either leg; expected heel strike, toe off and the next heel "
                                  "strike of one foot (the contact columns)"}});
  render::GaitCurvesInput input{curves.left, curves.right, {}};
  input.title = "Joint angles over the stride: " + folder.filename().string() + " (" +
                std::to_string(curves.left_strides) + " left, " + std::to_string(curves.right_strides) +
                " right strides)";
  save(render::gait_curves_figure(input), out);
}

void plot_controller(const fs::path& file, const fs::path& out) {
  if (!fs::is_regular_file(file)) throw UsageError(file.string() + ": no such file (expected an FLL controller)");
  require_image_name(out);
  auto engine = fuzzy::read_controller_file(file);
  if (!engine.ok()) throw InputError(engine.errors());
  auto controller = fuzzy::Controller::build(*engine);
  if (!controller.ok()) throw InputError(controller.errors());
  if (engine->inputs.empty() || engine->outputs.empty())
    throw InputError(Diagnostics{{file.string(), 0, 0, "expected at least one input and one output variable to plot"}});
  const std::string title = "Controller " + (engine->name.empty() ? file.stem().string() : engine->name);
  save(render::controller_figure(*engine, *controller, title), out);
}

}  // namespace

void add_plot_commands(CLI::App& app) {
  auto* plot = app.add_subcommand("plot", "Plots of a walk's joint curves or of a controller (PNG or SVG)");
  plot->require_subcommand(1);

  struct Options {
    std::string input, out;
  };
  auto curves_options = std::make_shared<Options>();
  auto* curves = plot->add_subcommand(
      "curves", "A walk's cycle-normalized hip, knee and ankle curves against Winter's and Schwartz's references");
  curves->add_option("DIR", curves_options->input, "The walk's output folder (motion.csv)")->required();
  curves->add_option("--out", curves_options->out, "FILE.png or FILE.svg")->required();
  curves->callback([curves_options] { plot_curves(curves_options->input, curves_options->out); });

  auto controller_options = std::make_shared<Options>();
  auto* controller = plot->add_subcommand(
      "controller", "A controller's membership functions and its control curve (one input) or surface (two)");
  controller->add_option("FILE", controller_options->input, "The controller, FILE.fll")->required();
  controller->add_option("--out", controller_options->out, "FILE.png or FILE.svg")->required();
  controller->callback([controller_options] { plot_controller(controller_options->input, controller_options->out); });
}

}  // namespace fuzzygait::cli
