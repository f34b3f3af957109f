// `fuzzygait fuzzy ...`: evaluate, format and check FLL controllers.
#include <CLI/CLI.hpp>

#include "cli_errors.hpp"
#include "commands.hpp"

namespace fuzzygait::cli {

void add_fuzzy_commands(CLI::App& app) {
  auto* fuzzy = app.add_subcommand("fuzzy", "Fuzzy controllers: evaluate, format and check FLL files");
  fuzzy->require_subcommand(1);
}

}  // namespace fuzzygait::cli
