#pragma once
/// \file The three kinds of failure (STYLE.md §7): bad input, numerical outcome, misuse.
#include <stdexcept>
#include <string>
#include <version>

#ifdef __cpp_lib_source_location
#include <source_location>
#endif

namespace tmdfe {

#ifdef __cpp_lib_source_location
using CodeLocation = std::source_location;
#else
/// std::source_location's members from the compiler builtins, for a standard library whose
/// <source_location> the compiler cannot use (clang 14 with libstdc++ 12: the fuzz build).
struct CodeLocation {
  static constexpr CodeLocation current(const char* file = __builtin_FILE(),
                                        unsigned line = __builtin_LINE(),
                                        const char* function = __builtin_FUNCTION()) noexcept {
    return CodeLocation{file, line, function};
  }
  constexpr const char* file_name() const noexcept { return file_; }
  constexpr unsigned line() const noexcept { return line_; }
  constexpr const char* function_name() const noexcept { return function_; }
  const char* file_;
  unsigned line_;
  const char* function_;
};
#endif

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

/// The results could not be written (disk full, file size limit, permission lost while
/// running, ...). Reported like bad input (exit code 1): the user must change the output
/// location or free space, not the case. The message names the folder or file and the reason.
class OutputError : public InputError {
 public:
  using InputError::InputError;
};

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

[[noreturn]] void assertion_failed(const char* expr, const CodeLocation& where);

}  // namespace tmdfe

/// Checks an internal invariant in every build type; throws InternalError naming the source.
#define TMDFE_ASSERT(expr) \
  ((expr) ? void(0) : ::tmdfe::assertion_failed(#expr, ::tmdfe::CodeLocation::current()))
