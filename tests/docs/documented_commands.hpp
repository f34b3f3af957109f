#pragma once
// What the docs show a user: the `fuzzygait` command lines in their fenced shell blocks, and the relative
// links between pages. The test runs every command on the built tree and follows every link.
#include <string>
#include <vector>

namespace fuzzygait::testing {

struct DocumentedCommand {
  std::string file;  // the page, relative to the source tree
  std::size_t line = 0;
  std::string command;
};

// The command lines in ```sh / ```bash / ```shell blocks of a Markdown text (an optional "$ " prompt before,
// continuation lines joined, comments and blank lines left out), but for the Quick start's `bash scripts/...`
// (setting up the machine and running this suite) and the viewer, which needs a display. A line that starts
// with `fuzzygait ` runs the built command line.
std::vector<DocumentedCommand> documented_commands(const std::string& text, const std::string& file);

// The targets of the page's relative links ([text](path) and ![alt](path)), anchors dropped; web addresses
// and pure anchors are left out.
std::vector<std::string> relative_links(const std::string& text);

}  // namespace fuzzygait::testing
