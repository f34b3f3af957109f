#include "documented_commands.hpp"

#include <sstream>

namespace fuzzygait::testing {
namespace {

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool is_shell_fence(const std::string& line) {
  return line == "```sh" || line == "```bash" || line == "```shell" || line == "```console";
}

}  // namespace

std::vector<DocumentedCommand> documented_commands(const std::string& text, const std::string& file) {
  std::vector<DocumentedCommand> commands;
  std::istringstream in(text);
  bool shell = false, fenced = false;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string t = trimmed(line);
    if (starts_with(t, "```")) {
      fenced = !fenced;
      shell = fenced && is_shell_fence(t);
      continue;
    }
    if (!shell) continue;
    std::string command = starts_with(t, "$ ") ? t.substr(2) : t;
    if (command.empty() || command.front() == '#' || starts_with(command, "bash scripts/") ||
        command.find("fuzzygait-viewer") != std::string::npos)
      continue;
    const std::size_t first = number;
    while (!command.empty() && command.back() == '\\' && std::getline(in, line)) {
      ++number;
      command.pop_back();
      command += " " + trimmed(line);
    }
    commands.push_back({file, first, command});
  }
  return commands;
}

std::vector<std::string> relative_links(const std::string& text) {
  std::vector<std::string> links;
  for (auto at = text.find("]("); at != std::string::npos; at = text.find("](", at + 2)) {
    const auto end = text.find(')', at + 2);
    if (end == std::string::npos) break;
    std::string target = text.substr(at + 2, end - at - 2);
    if (target.empty() || target.front() == '#' || target.find("://") != std::string::npos ||
        target.find(' ') != std::string::npos)
      continue;
    if (const auto hash = target.find('#'); hash != std::string::npos) target.resize(hash);
    links.push_back(target);
  }
  return links;
}

}  // namespace fuzzygait::testing
