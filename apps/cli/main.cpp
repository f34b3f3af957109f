// fuzzygait: the command line. Parses arguments, runs one command, maps failures to exit statuses.
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli_errors.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace fuzzygait::cli;
  CLI::App app{"fuzzygait: human walks driven by fuzzy controllers an animator can read"};
  app.require_subcommand(1);
  add_fuzzy_commands(app);
  add_walk_commands(app);
  add_plot_commands(app);
  add_render_commands(app);
  add_learn_commands(app);
  add_train_commands(app);
  add_fit_style_commands(app);
  add_analyze_commands(app);
  add_compare_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "fuzzygait: " << e.what() << "\n(run with --help for usage)\n";
    return kExitUsageError;
  } catch (const UsageError& e) {
    std::cerr << "fuzzygait: " << e.what() << "\n";
    return kExitUsageError;
  } catch (const InputError& e) {
    std::cerr << e.what();
    if (std::string_view(e.what()).empty() || std::string_view(e.what()).back() != '\n') std::cerr << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "fuzzygait: " << e.what() << "\n";
    return kExitInputError;
  }
  return 0;
}
