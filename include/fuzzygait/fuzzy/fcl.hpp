#pragma once
// The IEC 61131-7 Fuzzy Control Language (.fcl), as fuzzylite 6 imports and exports it: FUNCTION_BLOCK,
// VAR_INPUT / VAR_OUTPUT, FUZZIFY and DEFUZZIFY blocks with fuzzylite's shapes (and the standard's points and
// singletons), RULEBLOCKs with fuzzylite's rules. Read into the same Engine an FLL file gives; written back
// where the engine can be said in FCL.
#include <string>
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

// `file_name` only names the text in messages; every problem with file:line:column and what was expected.
Result<Engine> read_fcl(std::string_view text, std::string_view file_name);

// The engine as FCL; what fuzzylite's FCL cannot say (an activation other than General, a sampling resolution
// other than 100, an input that locks its range, Takagi-Sugeno reading of monotonic terms) is refused, naming
// it.
Result<std::string> write_fcl(const Engine& engine);

}  // namespace fuzzygait::fuzzy
