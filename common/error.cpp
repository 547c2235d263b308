#include "common/error.h"

namespace tmdfe {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

InputError::InputError(const SourceLocation& where, const std::string& key_path,
                       const std::string& what)
    : std::runtime_error(where.str() + ": " + key_path + ": " + what) {}

InputError input_error(const SourceLocation& where, const std::string& key_path,
                       const std::string& what) {
  if (where.file.empty()) return InputError(key_path + ": " + what);
  return InputError(where, key_path, what);
}

void assertion_failed(const char* expr, const CodeLocation& where) {
  throw InternalError(std::string("internal error: assertion '") + expr + "' failed at " +
                      where.file_name() + ":" + std::to_string(where.line()) + " in " +
                      where.function_name());
}

}  // namespace tmdfe
