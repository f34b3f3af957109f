// The one place a controller file's format is chosen by its extension.
#include "fuzzygait/fuzzy/controller_file.hpp"

#include "file_text.hpp"
#include "fuzzygait/fuzzy/fcl.hpp"
#include "fuzzygait/fuzzy/fis.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {

Result<Engine> read_controller_text(std::string_view text, std::string_view file_name) {
  const auto extension = std::filesystem::path(file_name).extension();
  if (extension == ".fis") return read_fis(text, file_name);
  if (extension == ".fcl") return read_fcl(text, file_name);
  return read_fll(text, file_name);
}

Result<Engine> read_controller_file(const std::filesystem::path& path) {
  auto text = read_file_text(path);
  if (!text) return text.errors();
  return read_controller_text(*text, path.string());
}

}  // namespace fuzzygait::fuzzy
