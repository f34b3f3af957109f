// Docs that stay true: every command in the fenced shell blocks of README.md and docs/*.md (documented_commands.hpp
// says which lines) runs on the built tree and exits 0, in order within its page (a later command may read what an earlier one wrote),
// from a scratch checkout: the source tree's files linked in, `build` the tree under test, ../shared beside
// it. Every relative link of those pages names a file that exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "documented_commands.hpp"
#include "hardening/scratch_dir.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::testing {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> pages() {
  std::vector<fs::path> found{source_dir() / "README.md"};
  for (const auto& entry : fs::directory_iterator(source_dir() / "docs"))
    if (entry.path().extension() == ".md") found.push_back(entry.path());
  std::sort(found.begin() + 1, found.end());
  return found;
}

std::string page_name(const fs::path& page) { return fs::relative(page, source_dir()).string(); }

// A checkout to run in: every top-level entry of the source tree linked (but build folders and out/),
// build -> the tree under test, ../shared -> the shared data.
fs::path scratch_checkout(const ScratchDir& dir) {
  const fs::path repo = dir / "checkout";
  fs::create_directories(repo);
  for (const auto& entry : fs::directory_iterator(source_dir())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("build", 0) == 0 || name == "out" || name.front() == '.') continue;
    fs::create_symlink(entry.path(), repo / name);
  }
  const fs::path build = fs::path(cli_path()).parent_path().parent_path().parent_path();
  fs::create_directory_symlink(build, repo / "build");
  fs::create_directory_symlink(shared_dir(), dir / "shared");
  return repo;
}

CommandResult run_documented(const fs::path& checkout, const DocumentedCommand& c) {
  std::string command = c.command;
  if (command.rfind("fuzzygait ", 0) == 0) command = "build/apps/cli/fuzzygait " + command.substr(10);
  // In its own shell, so that the command's own redirections are its own; five minutes at most.
  std::string quoted;
  for (char ch : command) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return run_command("cd " + checkout.string() + " && timeout 300 bash -c '" + quoted + "'");
}

TEST(DocumentedCommands, EveryCommandInTheDocsRuns) {
  const ScratchDir dir("documented_commands");
  const fs::path checkout = scratch_checkout(dir);
  std::size_t ran = 0;
  for (const auto& page : pages()) {
    for (const auto& c : documented_commands(read_text(page), page_name(page))) {
      const auto result = run_documented(checkout, c);
      EXPECT_EQ(result.exit_code, 0) << c.file << ":" << c.line << ": " << c.command << "\n" << result.err.substr(0, 2000);
      ++ran;
    }
  }
  EXPECT_GE(ran, 10u) << "the docs show fewer commands than expected: is the block syntax still ```sh?";
}

TEST(DocumentedCommands, EveryRelativeLinkNamesAFile) {
  for (const auto& page : pages())
    for (const auto& link : relative_links(read_text(page)))
      EXPECT_TRUE(fs::exists(page.parent_path() / link)) << page_name(page) << " links to " << link;
}

// The README's C and C++ blocks are excerpts of examples/first_walk.c and .cpp, which the build compiles and
// the tests run: every line the README shows is a line of the file.
TEST(DocumentedCommands, TheReadmesCodeIsTheExamplesCode) {
  const std::string readme = read_text(source_dir() / "README.md");
  for (const auto& [fence, file] : {std::pair{std::string("```c\n"), "examples/first_walk.c"},
                                    std::pair{std::string("```cpp\n"), "examples/first_walk.cpp"}}) {
    const auto begin = readme.find(fence);
    ASSERT_NE(begin, std::string::npos) << "README.md has no " << fence;
    const auto end = readme.find("```", begin + fence.size());
    const std::string example = read_text(source_dir() / file);
    std::istringstream block(readme.substr(begin + fence.size(), end - begin - fence.size()));
    std::size_t shown = 0;
    for (std::string line; std::getline(block, line);) {
      if (line.find_first_not_of(" ") == std::string::npos || line.find("...") != std::string::npos) continue;
      EXPECT_NE(example.find(line + "\n"), std::string::npos) << file << " has no line \"" << line << "\"";
      ++shown;
    }
    EXPECT_GE(shown, 5u) << fence;
  }
}

// The check itself: a command that does not exist, or a wrong option, fails it.
TEST(DocumentedCommands, ACommandThatDoesNotExistFails) {
  const std::string page =
      "Try:\n\n```sh\n# a comment\nfuzzygait sprint --fast\n$ fuzzygait walk \\\n  --bogus 1 --out out/x\n"
      "bash scripts/test.sh\n```\n\n```json\nfuzzygait walk\n```\n";
  const auto commands = documented_commands(page, "page.md");
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[0].line, 5u);
  EXPECT_EQ(commands[1].command, "fuzzygait walk  --bogus 1 --out out/x");
  const ScratchDir dir("documented_commands_bad");
  const fs::path checkout = scratch_checkout(dir);
  for (const auto& c : commands) EXPECT_NE(run_documented(checkout, c).exit_code, 0) << c.command;
  EXPECT_EQ(relative_links("[a](docs/x.md#top) [b](https://example.org) [c](#here) ![d](img/e.png)"),
            (std::vector<std::string>{"docs/x.md", "img/e.png"}));
}

}  // namespace
}  // namespace fuzzygait::testing
