/// \file study::read_case: loads the YAML file and reads its top-level keys in a fixed
/// order (definitions before references), so the first error reported is deterministic.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study/case/case.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study {

namespace {

using detail::Field;
using detail::MapField;

constexpr const char* kTopKeys =
    "format, title, materials, sections, shell_sections, platforms, meshes, nodes, bodies, "
    "node_sets, members, supports, point_masses, mounts, damping, absorbers, loads, "
    "measurements, analyses";

std::string load_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": cannot read the case file: it is a directory");
  }
  if (std::filesystem::is_character_file(path, ec) || std::filesystem::is_block_file(path, ec)) {
    // /dev/zero would be read without end.
    throw InputError(path + ": cannot read the case file: it is a device");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open the case file (" + std::strerror(errno) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the case file");
  return text.str();
}

YAML::Node load_document(const std::string& text, const std::string& path) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    const SourceLocation where{path, e.mark.is_null() ? 0 : e.mark.line + 1,
                               e.mark.is_null() ? 0 : e.mark.column + 1};
    throw InputError(where.str() + ": YAML syntax error: " + e.msg);
  }
  if (docs.empty() || (docs.size() == 1 && docs[0].IsNull())) {
    throw InputError(path +
                     ":1:1: the case file is empty; expected a mapping with the "
                     "top-level keys " +
                     std::string(kTopKeys));
  }
  if (docs.size() > 1) {
    const YAML::Mark m = docs[1].Mark();
    throw InputError(SourceLocation{path, m.line + 1, m.column + 1}.str() +
                     ": a second YAML document ('---'); a case file holds exactly one");
  }
  return docs[0];
}

}  // namespace

Case read_case(const std::string& path) { return parse_case(load_text(path), path); }

Case parse_case(const std::string& text, const std::string& path) {
  Case c;
  c.file = path;
  const YAML::Node doc = load_document(text, path);
  // Field keeps a pointer to the file name: c.file must not move while fields live.
  const Field root = Field::root(c.file, doc);
  if (!root.is_map()) {
    root.fail("the top level is " + (root.is_list() ? "a list" : root.shown()) +
              "; expected a mapping with the top-level keys " + kTopKeys);
  }
  const MapField top(root, "a mapping");
  top.allow_only({"format", "title", "materials", "sections", "shell_sections", "platforms",
                  "meshes", "nodes", "bodies", "node_sets", "members", "supports",
                  "point_masses", "mounts", "damping", "absorbers", "loads", "measurements",
                  "analyses"});

  if (auto f = top.find("format")) {
    if (detail::integer(*f) != 1) f->fail_expected("1 (this program reads case format v1)");
  }
  if (auto f = top.find("title"); f && !f->is_null()) c.title = detail::text(*f, "a line of text");

  detail::CaseReader r{c, {}, {}, {}, {}, {}, {}};
  const auto read = [&](const char* key, void (*reader)(const Field&, detail::CaseReader&)) {
    if (auto f = top.find(key)) reader(*f, r);
  };
  read("materials", detail::read_materials);
  read("sections", detail::read_sections);
  read("shell_sections", detail::read_shell_sections);
  read("platforms", detail::read_platforms);
  read("meshes", detail::read_meshes);
  read("nodes", detail::read_nodes);
  read("bodies", detail::read_bodies);
  if (c.nodes.empty() && c.bodies.empty() && c.platforms.empty() && c.meshes.empty()) {
    const auto nodes = top.find("nodes");
    Field(c.file, YAML::Node(), "nodes", nodes ? nodes->where() : root.where())
        .fail("the case defines no nodes and no bodies (nor platforms or meshes); expected at "
              "least one of them");
  }
  read("node_sets", detail::read_node_sets);
  read("members", detail::read_members);
  read("supports", detail::read_supports);
  read("point_masses", detail::read_point_masses);
  read("mounts", detail::read_mounts);
  read("damping", detail::read_damping);
  read("absorbers", detail::read_absorbers);
  read("loads", detail::read_loads);
  read("measurements", detail::read_measurements);
  detail::read_analyses(top.require("analyses"), r);
  c.pending = std::make_shared<const detail::PendingChecks>(detail::PendingChecks{
      std::move(r.names), std::move(r.group_checks), std::move(r.member_checks)});
  return c;
}

}  // namespace tmdfe::study
