#pragma once
// MATLAB's Fuzzy Logic Toolbox format (.fis), as fuzzylite 6 imports and exports it: [System], [InputN],
// [OutputN] and [Rules], rules as term indices (fuzzylite's hedges in their fractions). Read into the same
// Engine an FLL file gives; written back where the engine can be said in FIS.
#include <string>
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

// `file_name` only names the text in messages; every problem with file:line:column and what was expected.
Result<Engine> read_fis(std::string_view text, std::string_view file_name);

// The engine as FIS; what FIS cannot say (several rule blocks or outputs with different aggregations or
// defuzzifiers, a rule that is not a plain and/or of one proposition per variable, a hedge FIS has no code
// for...) is refused, naming it.
Result<std::string> write_fis(const Engine& engine);

}  // namespace fuzzygait::fuzzy
