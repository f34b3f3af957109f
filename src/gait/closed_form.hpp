#pragma once
// The style and frontal controllers are evaluated in closed form only (the engine's exact path), so that a
// key pose is the rule's value and `learn` can fit it: both build their engine through this.
#include <string>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::gait {

// The engine compiled in its exact form, every output in closed form; else every problem, each naming `file`
// (and the output's line where it is one output's).
Result<fuzzy::Controller> build_closed_form(const fuzzy::Engine& engine, const std::string& file);

}  // namespace fuzzygait::gait
