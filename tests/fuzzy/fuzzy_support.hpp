#pragma once
// Helpers for the fuzzy tests: fuzzylite's shipped examples, its binary as an oracle, dataset comparison.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzzygait/fuzzy/batch.hpp"
#include "fuzzygait/fuzzy/controller_file.hpp"
#include "fuzzygait/fuzzy/fld.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/io/atomic_file.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::testing {

// The Debian package `fuzzylite` installs 31 FLL engines and 18 FLD datasets here.
inline std::filesystem::path fuzzylite_examples() {
  if (const char* dir = std::getenv("FUZZYLITE_EXAMPLES")) return dir;
  return "/usr/share/doc/fuzzylite/examples";
}

inline std::vector<std::filesystem::path> example_files(std::string_view extension) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(fuzzylite_examples(), ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); ++it)
    if (it->path().extension() == extension) files.push_back(it->path());
  std::sort(files.begin(), files.end());
  return files;
}

// The FLL files of the controller sets the project ships (data/controllers/<set>/*.fll), sorted.
inline std::vector<std::filesystem::path> walk_controller_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& set :
       std::filesystem::directory_iterator(std::filesystem::path(FUZZYGAIT_SOURCE_DIR) / "data/controllers"))
    for (const auto& file : std::filesystem::directory_iterator(set.path()))
      if (file.path().extension() == ".fll") files.push_back(file.path());
  std::sort(files.begin(), files.end());
  return files;
}

inline std::string example_name(const std::filesystem::path& path) {
  std::string name = std::filesystem::relative(path, fuzzylite_examples()).replace_extension().string();
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

// A controller file in any format fuzzygait reads (FLL, FIS, FCL: controller_file.hpp).
inline fuzzy::Engine read_engine_or_fail(const std::filesystem::path& path) {
  auto engine = fuzzy::read_controller_file(path);
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  return engine.ok() ? engine.value() : fuzzy::Engine{};
}

// fuzzygait's outputs for an engine on the input columns of `inputs`.
inline fuzzy::Dataset ours(const fuzzy::Engine& engine, const fuzzy::Dataset& inputs) {
  auto controller = fuzzy::Controller::build(engine);
  EXPECT_TRUE(controller.ok()) << to_string(controller.errors());
  if (!controller) return {};
  auto out = fuzzy::evaluate_dataset(engine, *controller, inputs, "inputs");
  EXPECT_TRUE(out.ok()) << to_string(out.errors());
  return out.ok() ? *out : fuzzy::Dataset{};
}

inline fuzzy::Dataset read_dataset_or_fail(const std::filesystem::path& path) {
  auto dataset = fuzzy::read_fld(read_text(path), path.string());
  EXPECT_TRUE(dataset.ok()) << to_string(dataset.errors());
  return dataset.ok() ? dataset.value() : fuzzy::Dataset{};
}

inline bool fuzzylite_available() {
  return run_command("command -v fuzzylite").exit_code == 0;
}

inline std::filesystem::path scratch_dir() {
  auto dir = std::filesystem::temp_directory_path() / ("fuzzygait_fuzzy_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// fuzzylite's outputs for `fll` on the input columns of `inputs` (12 decimals).
inline fuzzy::Dataset fuzzylite_outputs(const std::string& fll, const fuzzy::Dataset& inputs,
                                        const std::string& tag) {
  const auto dir = scratch_dir();
  const auto fll_path = dir / (tag + ".fll"), in_path = dir / (tag + ".in.fld"),
             out_path = dir / (tag + ".out.fld");
  EXPECT_EQ(io::write_file_atomically(fll_path, fll), "");
  EXPECT_EQ(io::write_file_atomically(in_path, fuzzy::write_fld(inputs, 12)), "");
  const auto result = run_command("fuzzylite -i " + fll_path.string() + " -of fld -d " + in_path.string() +
                                  " -o " + out_path.string() + " -decimals 12");
  EXPECT_EQ(result.exit_code, 0) << result.err << result.out;
  return read_dataset_or_fail(out_path);
}

// Same names, same rows; NaN where the other has NaN; else within `tolerance`, relative where |y| > 1.
inline void expect_same_dataset(const fuzzy::Dataset& expected, const fuzzy::Dataset& actual,
                                double tolerance, const std::string& what) {
  ASSERT_EQ(expected.names, actual.names) << what;
  ASSERT_EQ(expected.rows.size(), actual.rows.size()) << what;
  int reported = 0;
  for (std::size_t r = 0; r < expected.rows.size(); ++r) {
    for (std::size_t c = 0; c < expected.names.size(); ++c) {
      const double e = expected.rows[r][c], a = actual.rows[r][c];
      const bool same = (std::isnan(e) && std::isnan(a)) || e == a ||
                        std::abs(e - a) <= tolerance * std::max(1.0, std::abs(e));
      if (!same && reported++ < 5)
        ADD_FAILURE() << what << ": row " << r + 1 << ", column " << expected.names[c] << ": expected " << e
                      << ", got " << a;
    }
  }
}

}  // namespace fuzzygait::testing
