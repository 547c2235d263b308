/// \file study::read_case: loads the YAML file (and the files it includes) and reads its
/// top-level keys in a fixed order (definitions before references), so the first error
/// reported is deterministic. Each key is read from the case file, then from the included
/// files in include order (read_case_include.h).
#include "study/case/case.h"
#include "study/case/case_keys.h"
#include "study/case/read_case_include.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study {

namespace {

using detail::Field;
using detail::MapField;

/// "format, title, materials, ...": the top-level keys (table "case").
std::string top_keys() {
  std::string out;
  for (const std::string& k : keys::names("case")) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace

Case read_case(const std::string& path) {
  return parse_case(detail::load_text(path, path, "case file"), path);
}

Case parse_case(const std::string& text, const std::string& path) {
  Case c;
  c.file = path;
  const YAML::Node doc = detail::load_document(path, text, "a case file");
  if (!doc.IsDefined() || doc.IsNull()) {
    throw InputError(path +
                     ":1:1: the case file is empty; expected a mapping with the "
                     "top-level keys " +
                     top_keys());
  }
  // Field keeps a pointer to the file name: c.file must not move while fields live.
  const Field root = Field::root(c.file, doc);
  if (!root.is_map()) {
    root.fail("the top level is " + (root.is_list() ? "a list" : root.shown()) +
              "; expected a mapping with the top-level keys " + top_keys());
  }
  const MapField top(root, "a mapping");
  top.allow_only(keys::names("case"));
  // Included files' fields point to names held here: it outlives every reader below.
  const detail::IncludedFiles included(top);
  included.check_unique_names();

  if (auto f = top.find("format")) {
    if (detail::integer(*f) != 1) f->fail_expected("1 (this program reads case format v1)");
  }
  if (auto f = top.find("title"); f && !f->is_null()) c.title = detail::text(*f, "a line of text");

  detail::CaseReader r{c, {}, {}, {}, {}, {}, {}};
  const auto read = [&](const char* key, void (*reader)(const Field&, detail::CaseReader&)) {
    for (const MapField& t : included.tops()) {
      if (auto f = t.find(key)) reader(*f, r);
    }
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
