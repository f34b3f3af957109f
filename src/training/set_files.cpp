// A controller set's files from a shipped set or a folder.
#include "fuzzygait/training/set_files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/builtin_controllers.hpp"

namespace fuzzygait::training {
namespace {

std::optional<std::string> builtin_text(std::string_view set, const std::string& file) {
  const std::string wanted = std::string(set) + "/" + file;
  for (const auto& f : gait::builtin_controller_files()) {
    if (f.path == wanted) return std::string(f.text);
  }
  return std::nullopt;
}

std::optional<std::string> folder_text(const std::filesystem::path& folder, const std::string& file) {
  std::ifstream in(folder / file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

Result<SetFiles> read_set_files(std::string_view from) {
  const bool builtin = gait::ControllerSet::is_builtin(from);
  std::error_code ec;
  if (!builtin && !std::filesystem::is_directory(std::filesystem::path(from), ec))
    return Diagnostics{{std::string(from), 0, 0, "neither a shipped set (default, light, heavy) nor a folder"}};
  SetFiles files;
  files.label = builtin ? "data/controllers/" + std::string(from) : std::string(from);
  const auto read = [&](const std::string& file) {
    return builtin ? builtin_text(from, file) : folder_text(std::filesystem::path(from), file);
  };
  Diagnostics problems;
  for (std::size_t k = 0; k < gait::kControllerCount; ++k) {
    const std::string file = std::string(gait::controller_info(static_cast<gait::ControllerId>(k)).file) + ".fll";
    auto text = read(file);
    if (!text) {
      problems.push_back({files.label + "/" + file, 0, 0, "missing: every controller set needs this file"});
      continue;
    }
    files.fll[k] = std::move(*text);
  }
  if (!problems.empty()) return problems;
  files.style_json = read("style.json");
  files.style_fll = read("style.fll");
  files.frontal_fll = read("frontal.fll");
  return files;
}

Result<std::array<fuzzy::Engine, gait::kControllerCount>> read_engines(const SetFiles& files) {
  std::array<fuzzy::Engine, gait::kControllerCount> engines;
  Diagnostics problems;
  for (std::size_t k = 0; k < gait::kControllerCount; ++k) {
    const std::string file =
        files.label + "/" + gait::controller_info(static_cast<gait::ControllerId>(k)).file + ".fll";
    auto engine = fuzzy::read_fll(files.fll[k], file);
    if (!engine) {
      problems.insert(problems.end(), engine.errors().begin(), engine.errors().end());
      continue;
    }
    engines[k] = std::move(engine).value();
  }
  if (!problems.empty()) return problems;
  return engines;
}

Result<gait::Style> read_style(const SetFiles& files, std::vector<std::string>* keys_given) {
  if (!files.style_json) return gait::Style{};
  return gait::read_style_json(*files.style_json, files.label + "/style.json", {}, keys_given);
}

}  // namespace fuzzygait::training
