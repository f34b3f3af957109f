#pragma once
// A controller in any format fuzzygait reads, chosen by the file's extension: .fis is MATLAB's FIS (fis.hpp),
// .fcl the Fuzzy Control Language (fcl.hpp), anything else FLL (fll.hpp).
#include <filesystem>
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

// `file_name` gives the extension and names the text in messages.
Result<Engine> read_controller_text(std::string_view text, std::string_view file_name);
// A missing file is a diagnostic.
Result<Engine> read_controller_file(const std::filesystem::path& path);

}  // namespace fuzzygait::fuzzy
