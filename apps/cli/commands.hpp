#pragma once
// Each command family registers its subcommands on the application; see main.cpp for the list.
#include <CLI/CLI.hpp>

namespace fuzzygait::cli {

void add_fuzzy_commands(CLI::App& app);
void add_walk_commands(CLI::App& app);
void add_plot_commands(CLI::App& app);
void add_render_commands(CLI::App& app);
void add_learn_commands(CLI::App& app);
void add_train_commands(CLI::App& app);
void add_fit_style_commands(CLI::App& app);
void add_analyze_commands(CLI::App& app);
void add_compare_commands(CLI::App& app);

}  // namespace fuzzygait::cli
