#pragma once
// The files of a controller set, read once: a shipped set by name or a folder. Training starts from them and
// writes a set of the same form (set_files.hpp is what train, fit-style and the C API share).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/gait/controller_set.hpp"

namespace fuzzygait::training {

struct SetFiles {
  std::string label;                                  // names the set in messages
  std::array<std::string, gait::kControllerCount> fll;  // per ControllerId, the FLL text
  std::optional<std::string> style_json, style_fll;
  std::optional<std::string> frontal_fll;  // the 3D body's frontal controller, carried over unchanged
};

// A shipped set (default, light, heavy) or a folder holding one.
Result<SetFiles> read_set_files(std::string_view from);
Result<std::array<fuzzy::Engine, gait::kControllerCount>> read_engines(const SetFiles& files);
// style.json over Style's defaults; keys_given (when not null) receives the keys it names.
Result<gait::Style> read_style(const SetFiles& files, std::vector<std::string>* keys_given = nullptr);

}  // namespace fuzzygait::training
