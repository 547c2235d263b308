/// \file `include:`: loading the included files depth-first (cycles, repeats, missing and
/// empty files reported at the including entry) and the check that the merged mappings
/// define each name once.
#include "study/case/read_case_include.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

namespace tmdfe::study::detail {

namespace fs = std::filesystem;

namespace {

/// The case's top-level keys that are not mappings of named definitions.
const std::vector<std::string>& case_only_keys() {
  static const std::vector<std::string> keys = {"format",       "title",  "members", "supports",
                                                "point_masses", "mounts", "damping", "analyses"};
  return keys;
}

/// The start of every document of a YAML stream, read from the parser's events (no nodes are
/// built). Written by hand because yaml-cpp 0.7 (Debian 12) loops without end, allocating
/// without bound, in YAML::LoadAll on a stream such as "," (jbeder/yaml-cpp#1040, fixed upstream
/// after 0.8 by #1319): its parser reports an empty document at the same token again and again.
/// `stuck()` tells that the last document consumed no input. Found by tests/fuzz/fuzz_case.
class DocumentStarts final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { marks_.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

  bool stuck() const {
    const auto n = marks_.size();
    return n >= 2 && marks_[n - 1].pos <= marks_[n - 2].pos;
  }
  const std::vector<YAML::Mark>& marks() const { return marks_; }
  /// Where document i's content begins (its first node; the document's start if it has none).
  YAML::Mark content(std::size_t i) const { return i < first_.size() ? first_[i] : marks_[i]; }

 private:
  void node(const YAML::Mark& m) {
    if (first_.size() < marks_.size()) first_.push_back(m);
  }
  std::vector<YAML::Mark> marks_;
  std::vector<YAML::Mark> first_;
};

/// Where each document's content begins; a token the parser cannot place (it would loop) is a
/// syntax error.
std::vector<YAML::Mark> document_starts(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  while (parser.HandleNextDocument(starts)) {
    if (!starts.stuck()) continue;
    const YAML::Mark m = starts.marks().back();
    const std::string token =
        m.pos >= 0 && static_cast<std::size_t>(m.pos) < text.size() ? text.substr(m.pos, 1) : "";
    throw InputError(SourceLocation{path, m.line + 1, m.column + 1}.str() +
                     ": YAML syntax error: unexpected '" + token +
                     "' (a flow-collection character outside [ ] or { })");
  }
  std::vector<YAML::Mark> out;
  for (std::size_t i = 0; i < starts.marks().size(); ++i) out.push_back(starts.content(i));
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// "include, materials, ...": what an included file may hold.
std::string included_keys_list() { return "include, " + joined(includable_keys()); }

/// Unknown keys of an included file: a key of the case that does not merge gets its own
/// message.
void check_included_keys(const MapField& m) {
  std::vector<std::string> allowed = includable_keys();
  allowed.insert(allowed.begin(), "include");
  const auto& only = case_only_keys();
  for (const MapField::Entry& e : m.entries()) {
    if (std::find(only.begin(), only.end(), e.key) == only.end()) continue;
    m.key(e).fail(
        "not allowed in an included file: only the mappings of named definitions (" +
        included_keys_list() +
        ") merge into the including case; lists, format, title and damping stay in the case "
        "file");
  }
  m.allow_only(allowed, " in an included file");
}

/// A canonical spelling of an existing path (for cycle and repeat checks).
std::string canonical_of(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal().string() : c.string();
}

}  // namespace

const std::vector<std::string>& includable_keys() {
  static const std::vector<std::string> keys = {
      "materials", "sections",  "shell_sections", "platforms", "meshes",      "nodes",
      "bodies",    "node_sets", "absorbers",      "loads",     "measurements"};
  return keys;
}

std::string load_text(const std::string& path, const std::string& prefix, std::string_view what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError(prefix + ": cannot read the " + std::string(what) + ": it is a directory");
  }
  if (fs::is_character_file(path, ec) || fs::is_block_file(path, ec)) {
    // /dev/zero would be read without end.
    throw InputError(prefix + ": cannot read the " + std::string(what) + ": it is a device");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(prefix + ": cannot open the " + std::string(what) + " (" +
                     std::strerror(errno) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(prefix + ": cannot read the " + std::string(what));
  return text.str();
}

YAML::Node load_document(const std::string& path, const std::string& text, std::string_view what) {
  try {
    const std::vector<YAML::Mark> starts = document_starts(path, text);
    if (starts.empty()) return YAML::Node(YAML::NodeType::Null);
    if (starts.size() > 1) {
      const YAML::Mark& m = starts[1];
      throw InputError(SourceLocation{path, m.line + 1, m.column + 1}.str() +
                       ": a second YAML document ('---'); " + std::string(what) +
                       " holds exactly one");
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const SourceLocation where{path, e.mark.is_null() ? 0 : e.mark.line + 1,
                               e.mark.is_null() ? 0 : e.mark.column + 1};
    throw InputError(where.str() + ": YAML syntax error: " + e.msg);
  }
}

IncludedFiles::IncludedFiles(const MapField& top) {
  tops_.push_back(top);
  const std::string& file = top.field().file();
  std::vector<std::string> chain{canonical_of(file)};
  include_all(top, chain);
}

/// `chain`: canonical paths of the files being included, the case file first (a cycle is a
/// file already on it).
void IncludedFiles::include_all(const MapField& top, std::vector<std::string>& chain) {
  const auto inc = top.find("include");
  if (!inc || inc->is_null()) return;
  for (const Field& item :
       inc->items("a list of YAML files to include, relative to this file, e.g. [designed.yaml]")) {
    const std::string given = text(item, "a YAML file path");
    if (given.empty()) item.fail_expected("a YAML file path");
    fs::path p(given);
    if (p.is_relative()) p = fs::path(item.file()).parent_path() / p;
    const std::string canonical = canonical_of(p);
    const auto on_chain = std::find(chain.begin(), chain.end(), canonical);
    if (on_chain != chain.end()) {
      std::string cycle;
      for (auto it = on_chain; it != chain.end(); ++it)
        cycle += fs::path(*it).filename().string() + " -> ";
      item.fail("'" + given + "' closes an include cycle (" + cycle + p.filename().string() +
                "); expected no file to include itself");
    }
    for (const Loaded& l : loaded_) {
      if (l.canonical != canonical) continue;
      item.fail("'" + given + "' is already included (at " + l.where.str() +
                "); expected each file once (its definitions would be given twice)");
    }
    const std::string prefix = item.where().str() + ": " + item.path() + ": '" + given + "'";
    const std::string content = load_text(p.string(), prefix, "included file " + p.string());
    names_.push_back(p.string());
    const YAML::Node doc = load_document(names_.back(), content, "an included file");
    if (!doc.IsDefined() || doc.IsNull()) {
      item.fail("'" + given + "': the included file " + p.string() +
                " is empty; expected a mapping with some of the top-level keys " +
                included_keys_list());
    }
    const Field root = Field::root(names_.back(), doc);
    if (!root.is_map()) {
      root.fail("the top level of an included file is " +
                (root.is_list() ? std::string("a list") : root.shown()) +
                "; expected a mapping with some of the top-level keys " + included_keys_list());
    }
    const MapField m(root, "a mapping");
    check_included_keys(m);
    loaded_.push_back({canonical, item.where()});
    tops_.push_back(m);
    chain.push_back(canonical);
    include_all(m, chain);
    chain.pop_back();
  }
}

void IncludedFiles::check_unique_names() const {
  if (tops_.size() < 2) return;
  for (const std::string& key : includable_keys()) {
    std::map<std::string, SourceLocation> first;
    for (const MapField& top : tops_) {
      const auto f = top.find(key);
      if (!f || !f->is_map()) continue;  // the key's reader reports a wrong type
      const MapField all(*f, "a mapping");
      for (const MapField::Entry& e : all.entries()) {
        const auto [it, inserted] = first.emplace(e.key, e.key_where);
        if (inserted) continue;
        all.key(e).fail("'" + e.key + "' is defined twice: first at " + it->second.str() +
                        "; the mappings of included files merge into the including case, and "
                        "each name may be defined once (remove or rename one)");
      }
    }
  }
}

}  // namespace tmdfe::study::detail
