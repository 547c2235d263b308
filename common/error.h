#pragma once
/// \file The three kinds of failure (STYLE.md §7): bad input, numerical outcome, misuse.
#include <source_location>
#include <stdexcept>
#include <string>

namespace tmdfe {

/// Where a value came from in an input file (1-based line and column; 0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:col" (or just "file" when the position is unknown).
  std::string str() const;
};

/// Bad user input. The message is complete: "file:line:col: key.path: value; expected rule".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  InputError(const SourceLocation& where, const std::string& key_path, const std::string& what);
};

/// InputError at `where`, or without the leading "file:line:col: " when `where` names no file
/// (the values were built in code, not read from a file).
InputError input_error(const SourceLocation& where, const std::string& key_path,
                       const std::string& what);

/// A numerical failure the user must hear about (not positive definite, not converged, ...).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Broken invariant inside tmdfe (a bug, not a user error).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void assertion_failed(const char* expr, const std::source_location& where);

}  // namespace tmdfe

/// Checks an internal invariant in every build type; throws InternalError naming the source.
#define TMDFE_ASSERT(expr) \
  ((expr) ? void(0) : ::tmdfe::assertion_failed(#expr, std::source_location::current()))
