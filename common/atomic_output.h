#pragma once
/// \file All-or-nothing output folder: every file is written into a staging folder beside the
/// output folder, and commit() puts the whole staging folder in its place with one atomic
/// rename (Linux renameat2 RENAME_EXCHANGE when the folder exists), so that a reader (or a
/// run killed at any moment) sees either the previous results folder, untouched, or the
/// complete new one: never a mix of two runs, never a partial folder.
#include <filesystem>
#include <string>

namespace tmdfe {

/// Throws InputError "<dir>: <reason>; <rule>" unless `dir` can become a results folder: a
/// folder that does not exist yet but can be created (the nearest existing ancestor is a
/// writable folder), or an existing folder that is empty or holds a results.json (a tmdfe
/// results folder: it is replaced as a whole) in a writable parent. Checked by creating and
/// removing a probe folder, so a read-only file system or missing permission is found too.
void check_output_folder(const std::filesystem::path& dir);

/// Removes the staging and replaced folders (.tmdfe-staging-*, .tmdfe-old-*) that runs
/// killed before their end left in `parent`; a replaced folder whose results folder is
/// missing (a run killed between the two renames of the fallback commit) is put back.
/// Folders of running processes are left alone.
void clean_stale_staging(const std::filesystem::path& parent);

class AtomicOutput {
 public:
  /// \param dir the output folder: checked by check_output_folder (InputError), the stale
  /// staging folders beside it cleaned; nothing is created until the first path().
  explicit AtomicOutput(std::filesystem::path dir);
  ~AtomicOutput();  ///< Removes the staging folder if commit() was not called.
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// Path to write `name` to (inside the staging folder, created on the first call).
  std::filesystem::path path(const std::string& name);
  /// Flushes the staged files to disk and puts the staging folder in the place of the output
  /// folder; the previous folder, if any, is removed only after that rename succeeded.
  /// Throws OutputError (nothing changed) if a step fails.
  void commit();
  const std::filesystem::path& dir() const { return dir_; }
  /// The staging folder (empty before the first path()).
  const std::filesystem::path& staging() const { return staging_; }

 private:
  std::filesystem::path dir_;  ///< absolute, normalised
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace tmdfe
