// Status names, the version, and turning C++ failures into fg_error.
#include <cstring>
#include <new>

#include "handles.hpp"

namespace fuzzygait::capi {

void clear_error(fg_error* error) {
  if (!error) return;
  error->status = FG_OK;
  error->message[0] = '\0';
}

void set_error(fg_error* error, fg_status status, const std::string& message) {
  if (!error) return;
  error->status = status;
  const std::size_t n = std::min(message.size(), sizeof(error->message) - 1);
  std::memcpy(error->message, message.data(), n);
  error->message[n] = '\0';
}

void set_error(fg_error* error, fg_status status, const Diagnostics& problems) {
  // One problem a line; settings have no file, so theirs start with the setting's name.
  std::string text;
  for (const auto& d : problems) {
    if (!text.empty()) text += '\n';
    text += d.file.empty() ? d.message : d.to_string();
  }
  set_error(error, status, text);
}

void set_error_from_exception(fg_error* error) {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    set_error(error, FG_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    set_error(error, FG_INTERNAL_ERROR, std::string("internal error: ") + e.what());
  } catch (...) {
    set_error(error, FG_INTERNAL_ERROR, "internal error");
  }
}

}  // namespace fuzzygait::capi

extern "C" {

const char* fg_status_name(fg_status status) {
  switch (status) {
    case FG_OK:
      return "FG_OK";
    case FG_INVALID_ARGUMENT:
      return "FG_INVALID_ARGUMENT";
    case FG_NOT_FOUND:
      return "FG_NOT_FOUND";
    case FG_MALFORMED_INPUT:
      return "FG_MALFORMED_INPUT";
    case FG_OUT_OF_MEMORY:
      return "FG_OUT_OF_MEMORY";
    case FG_INTERNAL_ERROR:
      return "FG_INTERNAL_ERROR";
  }
  return "FG_UNKNOWN_STATUS";
}

const char* fg_version(void) {
  return FUZZYGAIT_VERSION;
}

}  // extern "C"
