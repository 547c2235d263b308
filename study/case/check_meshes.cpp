/// \file study::check_mesh_references: the part of reading a case that needs its platforms
/// meshed and its Gmsh files read (PendingChecks, left by read_case), with read_case's messages.
#include <algorithm>
#include <set>

#include "study/case/read_case_parts.h"

namespace tmdfe::study {

namespace {

using detail::MemberCheck;
using detail::MeshGroupCheck;
using detail::NameInfo;
using detail::NameKind;
using detail::NameTable;

std::vector<std::string> group_names(const mesh::GmshMesh& g, int dim) {
  std::vector<std::string> out;
  for (const auto& pg : g.physical_groups) {
    if (pg.dim == dim) out.push_back(pg.name);
  }
  return out;
}

/// The group of `check` must be a physical group of its dimension (unknown → the groups
/// found); a members group must have no line parallel to its up direction.
void check_group(const MeshGroupCheck& check, const MeshDef& d, const mesh::GmshMesh& g) {
  const int dim = check.members ? 1 : 2;
  const std::string& name =
      check.members ? d.members[check.index].group : d.shells[check.index].group;
  const auto& groups = g.physical_groups;
  if (std::none_of(groups.begin(), groups.end(),
                   [&](const auto& pg) { return pg.name == name && pg.dim == dim; })) {
    std::string found;
    for (const auto& pg : groups) {
      found += (found.empty() ? "" : ", ") + pg.name + " (" + std::to_string(pg.dim) + "D)";
    }
    throw InputError(check.group_where, check.group_path,
                     "'" + name + "' is not a " + std::to_string(dim) +
                         "-dimensional physical group of " + d.file_as_given +
                         "; groups found: " + (found.empty() ? "none" : found) + "." +
                         detail::did_you_mean(name, group_names(g, dim)));
  }
  if (!check.members) return;
  const MeshDef::Members& md = d.members[check.index];
  for (Index e : g.element_groups.at(md.group)) {
    const mesh::GmshElement& el = g.elements[e];
    if (el.type != mesh::GmshElementType::line && el.type != mesh::GmshElementType::line3) {
      continue;
    }
    const Vec3 axis = (g.mesh.x(el.nodes[1]) - g.mesh.x(el.nodes[0])).normalized();
    if (md.up.cross(axis).norm() < kParallelSine) {
      throw InputError(check.up_where, check.up_path,
                       detail::fmt(md.up) + " is parallel to element " + std::to_string(el.tag) +
                           " of group '" + md.group + "' (line " + std::to_string(el.line) +
                           " of " + d.file_as_given +
                           "); expected an up direction not parallel to any of its lines");
    }
  }
}

/// The positions of a meshed platform's points (their deck nodes); its names were known to
/// read_case from the parameters.
void place_points(const std::string& name, const PlatformDef& d, const mesh::Platform& p,
                  NameTable& names) {
  const std::set<std::string> predicted = detail::platform_set_names(d.params);
  TMDFE_ASSERT(predicted.size() == p.mesh.sets().size() &&
               std::equal(predicted.begin(), predicted.end(), p.mesh.sets().begin(),
                          [](const std::string& a, const auto& b) { return a == b.first; }));
  for (const mesh::PlatformPoint& pt : d.params.points) {
    names.place(name + "." + pt.name, d.origin + p.mesh.x(p.mesh.find_set(pt.name)->front()));
  }
}

/// The names a Gmsh mesh defines: a node per named node, a node set per other physical group.
std::vector<std::pair<std::string, NameInfo>> mesh_names(const std::string& name, const MeshDef& d,
                                                         const mesh::GmshMesh& g) {
  std::vector<std::pair<std::string, NameInfo>> out;
  for (const auto& [set, nodes] : g.mesh.sets()) {
    const auto named = g.mesh.find(set);
    const Vec3 x = named ? g.mesh.x(*named) : Vec3::Zero();
    out.push_back({name + "." + set,
                   {named ? NameKind::node : NameKind::node_set, x, "", d.where,
                    "meshes." + name + "." + set}});
  }
  return out;
}

/// The length and up direction of a member that ends inside a platform or mesh.
void check_member(const MemberCheck& check, const MemberDef& d, const NameTable& names) {
  // An end in a platform or mesh the case no longer has stays unplaced.
  if (!names.placed(d.from.name) || !names.placed(d.to.name)) return;
  const NameInfo* a = names.find(d.from.name);
  const NameInfo* b = names.find(d.to.name);
  if (!a || !b) return;
  detail::check_member_length(d, *a, *b, check.to_where, check.to_path);
  if (d.up_given) detail::check_member_up(d, *a, *b, check.up_where, check.up_path);
}

}  // namespace

void check_mesh_references(const Case& c, const CaseMeshes& meshes) {
  if (!c.pending) return;  // a case made in code: no references to check
  const detail::PendingChecks& pending = *c.pending;
  NameTable names = pending.names;
  for (const auto& [name, d] : c.platforms) {
    if (const auto it = meshes.platforms.find(name); it != meshes.platforms.end()) {
      place_points(name, d, *it->second, names);
    }
  }
  for (const MeshGroupCheck& check : pending.groups) {
    const auto it = meshes.meshes.find(check.mesh);
    const auto def = std::find_if(c.meshes.begin(), c.meshes.end(),
                                  [&](const auto& m) { return m.first == check.mesh; });
    if (it != meshes.meshes.end() && def != c.meshes.end()) {
      check_group(check, def->second, *it->second);
    }
  }
  for (const auto& [name, d] : c.meshes) {
    if (const auto it = meshes.meshes.find(name); it != meshes.meshes.end()) {
      names.add_region_names(name, mesh_names(name, d, *it->second));
    }
  }
  // The references in the order they were read, each member after its own ends.
  const std::vector<detail::RegionReference>& refs = pending.names.deferred();
  std::size_t next = 0;
  const auto check_refs = [&](std::size_t until) {
    for (; next < until; ++next) {
      PointRef ref;
      names.resolve(refs[next].name, refs[next].where, refs[next].path, refs[next].use, ref);
    }
  };
  for (const MemberCheck& check : pending.members) {
    check_refs(check.after_refs);
    if (check.member < c.members.size()) check_member(check, c.members[check.member], names);
  }
  check_refs(refs.size());
}

}  // namespace tmdfe::study
