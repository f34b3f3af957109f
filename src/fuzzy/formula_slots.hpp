#pragma once
// Where a Function term's formula finds its variables: slot 0 is x (the value the term is evaluated at),
// then the input variables, then the output variables, in engine order.
#include <cstdint>

#include "expression.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

inline expression::Resolver formula_resolver(const Engine& engine) {
  return [&engine](std::string_view name) -> std::optional<std::uint32_t> {
    if (name == "x") return 0u;
    if (const auto i = engine.input_index(name)) return static_cast<std::uint32_t>(1 + *i);
    if (const auto o = engine.output_index(name))
      return static_cast<std::uint32_t>(1 + engine.inputs.size() + *o);
    return std::nullopt;
  };
}

inline std::size_t formula_slot_count(const Engine& engine) { return 1 + engine.inputs.size() + engine.outputs.size(); }

}  // namespace fuzzygait::fuzzy
