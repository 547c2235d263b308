#pragma once
/// \file All-or-nothing output: files are written into a staging folder and moved into the
/// output folder only when commit() is called, so a failed run leaves no partial results.
#include <filesystem>
#include <string>
#include <vector>

namespace tmdfe {

class AtomicOutput {
 public:
  /// \param dir the output folder (created on commit if missing).
  explicit AtomicOutput(std::filesystem::path dir);
  ~AtomicOutput();  ///< Removes the staging folder if commit() was not called.
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// Path to write `name` to (inside the staging folder).
  std::filesystem::path path(const std::string& name);
  /// Moves every staged file into the output folder (rename within one filesystem).
  void commit();
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::vector<std::string> names_;
  bool committed_ = false;
};

}  // namespace tmdfe
