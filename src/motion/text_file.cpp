#include "fuzzygait/motion/text_file.hpp"

#include <fstream>
#include <system_error>

namespace fuzzygait::motion {

Result<std::string> read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Diagnostics{{path.string(), 0, 0, "cannot read: no such file"}};
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Diagnostics{{path.string(), 0, 0, "cannot read: " + ec.message()}};
  if (size > kMaxTextFileBytes) {
    return Diagnostics{
        {path.string(), 0, 0, "file too large (" + std::to_string(size) + " bytes; at most 2 GiB expected)"}};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Diagnostics{{path.string(), 0, 0, "cannot open for reading"}};
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    return Diagnostics{{path.string(), 0, 0, "read failed"}};
  }
  return text;
}

}  // namespace fuzzygait::motion
