#pragma once
/// \file `include:` of a case file (internal to study/case): the files a case includes,
/// loaded depth-first, and the check that no name is defined in two of them. The top-level
/// mappings of named definitions (materials, ..., absorbers, loads, measurements) of every
/// included file merge into the case: read_case reads each such key from the case file
/// first, then from the included files in include order.
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "study/case/read_case_yaml.h"

namespace tmdfe::study::detail {

/// The top-level keys an included file may hold besides `include` (the mappings of named
/// definitions; lists, format, title and damping stay in the case file).
const std::vector<std::string>& includable_keys();

/// The text of a file. Throws InputError "<prefix>: cannot open the <what> (reason)" (or
/// "...: it is a directory", "...: cannot read ...").
std::string load_text(const std::string& path, const std::string& prefix, std::string_view what);

/// The one YAML document of `text`, read from `path`: a syntax error names path:line:col.
/// Returns a null node for an empty file; a second document is an InputError.
YAML::Node load_document(const std::string& path, const std::string& text, std::string_view what);

/// The case file's top-level mapping and those of every file it includes (recursively), in
/// reading order: the case's own first, then depth-first in include order. Errors name the
/// including entry (include[i]) for a file that cannot be opened, is empty, or closes a
/// cycle or is included a second time, and the included file's own position for anything
/// inside it. Holds the included files' names that its fields point to: not copyable.
class IncludedFiles {
 public:
  /// `top`: the case file's top-level mapping (its fields must outlive this object).
  explicit IncludedFiles(const MapField& top);
  IncludedFiles(const IncludedFiles&) = delete;
  IncludedFiles& operator=(const IncludedFiles&) = delete;

  const std::vector<MapField>& tops() const { return tops_; }
  /// Throws InputError at the later definition when a name under one of includable_keys()
  /// is defined in two files, naming the first.
  void check_unique_names() const;

 private:
  struct Loaded {
    std::string canonical;
    SourceLocation where;  ///< the include entry that loaded it
  };
  void include_all(const MapField& top, std::vector<std::string>& chain);

  std::deque<std::string> names_;  ///< file names the fields point to (stable addresses)
  std::vector<Loaded> loaded_;
  std::vector<MapField> tops_;
};

}  // namespace tmdfe::study::detail
