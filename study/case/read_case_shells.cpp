/// \file Readers for the shell part of a case: shell sections, generated platforms
/// (mesh::make_platform) and Gmsh meshes (mesh::read_gmsh). Platforms are generated and
/// meshes read here, once, so every name they define (points, node sets) is known to the
/// references that follow; the results are kept in the Case for build_model.
#include <cmath>
#include <filesystem>
#include <set>

#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

/// |sin| of the angle below which a member's up direction counts as parallel to a line.
constexpr double kParallel = 1e-6;

/// A beam or brace of a platform: {section, material} (+ per-kind keys read by the caller).
std::pair<std::string, std::string> beam_section(const MapField& m, const CaseReader& r) {
  return {reference(m.require("section"), r.section_names, "section"),
          reference(m.require("material"), r.material_names, "material")};
}

/// Depth (m) of a section for the eccentricity of a platform beam: h or d, or the `depth`
/// of a general section (an error at `f` when it has none).
double beam_depth(const Field& f, const CaseReader& r, const std::string& section) {
  const SectionDef& s = r.c.sections.at(section);
  switch (s.shape) {
    case SectionShape::rectangle:
    case SectionShape::rect_hollow:
    case SectionShape::i_section:
      return s.h;
    case SectionShape::circle:
    case SectionShape::tube:
      return s.d;
    case SectionShape::general:
      break;
  }
  if (s.depth > 0) return s.depth;
  f.fail("'" + section +
         "' is a general section without depth; expected a section whose depth is known "
         "(rectangle, rect_hollow, i_section: h; circle, tube: d), or add depth: m to '" +
         section + "' (platform beams hang below the deck by their depth)");
}

/// A coordinate in [lo, hi] (m).
double in_range(const Field& f, double lo, double hi) {
  const double v = number(f, "m");
  if (!(v >= lo && v <= hi)) f.fail_expected("a value in [" + fmt(lo) + ", " + fmt(hi) + "] (m)");
  return v;
}

void read_platform(const std::string& name, const MapField& m, CaseReader& r, PlatformDef& d) {
  m.allow_only({"length", "width", "origin", "shell", "element_size", "divisions", "node_plane",
                "edge_beams", "stiffeners", "cross_beams", "braces", "root", "points",
                "triangles"});
  mesh::PlatformParams& p = d.params;
  p.where = d.where;
  p.key = "platforms." + name;
  p.length = positive(m.require("length"), "length", "m");
  p.width = positive(m.require("width"), "width", "m");
  const double half = 0.5 * p.width;
  if (auto f = m.find("origin")) d.origin = vec3(*f, "the root-edge centre [x, y, z]", "m");
  const Field shell_f = m.require("shell");
  std::vector<std::string> shell_names;
  for (const auto& [n, s] : r.c.shell_sections) shell_names.push_back(n);
  d.shell = reference(shell_f, shell_names, "shell section");
  p.thickness = r.c.shell_sections.at(d.shell).thickness;

  const auto size_f = m.find("element_size"), div_f = m.find("divisions");
  if (size_f && div_f) div_f->fail("given with element_size; expected one of the two");
  if (size_f) {
    p.element_size = positive(*size_f, "element_size", "m");
  } else if (div_f) {
    const std::vector<Field> n = div_f->items("divisions [nx, ny]");
    if (n.size() != 2) div_f->fail_expected("divisions [nx, ny] (two integers >= 1)");
    p.nx = integer(n[0]), p.ny = integer(n[1]);
    if (p.nx < 1) n[0].fail_expected("an integer >= 1");
    if (p.ny < 1) n[1].fail_expected("an integer >= 1");
  } else {
    m.field().fail("required key is missing: element_size (m) or divisions [nx, ny]");
  }
  if (auto f = m.find("node_plane")) {
    const std::string s = text(*f, "mid_surface or underside");
    if (s == "mid_surface") {
      p.node_plane = mesh::DeckNodePlane::mid_surface;
    } else if (s == "underside") {
      p.node_plane = mesh::DeckNodePlane::underside;
    } else {
      f->fail("'" + s + "'; expected mid_surface or underside." +
              did_you_mean(s, {"mid_surface", "underside"}));
    }
  }
  if (auto f = m.find("triangles")) p.triangles = boolean(*f);

  if (auto f = m.find("edge_beams")) {
    const MapField e(*f, "edge beams {section, material}");
    e.allow_only({"section", "material"});
    const auto sm = beam_section(e, r);
    p.edge_beam_depth = beam_depth(e.require("section"), r, sm.first);
    d.beam_sections["edge_beam_neg_y"] = sm;
    d.beam_sections["edge_beam_pos_y"] = sm;
  }
  const auto read_beams = [&](const char* key, const char* coord, double lo, double hi,
                              std::vector<mesh::PlatformBeam>& out) {
    const auto f = m.find(key);
    if (!f) return;
    for (const Field& item :
         f->items(std::string("a list of {name, ") + coord + ", section, material}")) {
      const MapField b(item, std::string("a beam {name, ") + coord + ", section, material}");
      b.allow_only({"name", coord, "section", "material"});
      mesh::PlatformBeam pb;
      const Field nf = b.require("name");
      pb.name = text(nf, "a beam name");
      check_name(nf, pb.name, "platform beam");
      pb.position = in_range(b.require(coord), lo, hi);
      const auto sm = beam_section(b, r);
      pb.depth = beam_depth(b.require("section"), r, sm.first);
      if (d.beam_sections.count(pb.name)) {
        nf.fail("'" + pb.name +
                "' is already the name of a beam of this platform; expected "
                "unique beam names");
      }
      d.beam_sections[pb.name] = sm;
      out.push_back(pb);
    }
  };
  read_beams("stiffeners", "y", -half, half, p.stiffeners);
  read_beams("cross_beams", "x", 0.0, p.length, p.cross_beams);

  if (auto f = m.find("braces")) {
    for (const Field& item :
         f->items("a list of braces {name, wall_point, x, y, section, material, elements}")) {
      const MapField b(item, "a brace {name, wall_point, x, y, section, material, elements}");
      b.allow_only({"name", "wall_point", "x", "y", "section", "material", "elements"});
      mesh::PlatformBrace pb;
      const Field nf = b.require("name");
      pb.name = text(nf, "a brace name");
      check_name(nf, pb.name, "platform brace");
      const Field wf = b.require("wall_point");
      pb.wall_point = vec3(wf, "the wall end [0, y, z] (platform frame)", "m");
      if (pb.wall_point.x() != 0.0 || !(pb.wall_point.z() < 0.0)) {
        wf.fail(fmt(pb.wall_point) +
                "; expected a point on the wall below the deck: x = 0, "
                "z < 0 (platform frame)");
      }
      const Field xf = b.require("x");
      pb.x = in_range(xf, 0.0, p.length);
      if (!(pb.x > 0))
        xf.fail_expected("a value in (0, " + fmt(p.length) + "] (m; not on the wall)");
      pb.y = in_range(b.require("y"), -half, half);
      if (auto ef = b.find("elements")) {
        pb.divisions = integer(*ef);
        if (pb.divisions < 1) ef->fail_expected("an integer >= 1");
      }
      if (d.beam_sections.count(pb.name)) {
        nf.fail("'" + pb.name +
                "' is already the name of a beam of this platform; expected "
                "unique beam and brace names");
      }
      d.beam_sections[pb.name] = beam_section(b, r);
      p.braces.push_back(pb);
    }
  }
  if (auto f = m.find("root")) {
    if (f->is_scalar()) {
      const std::string v = f->node().Scalar();
      if (v == "free") {
        d.clamp_root = false;
      } else if (v != "edge") {
        f->fail_expected("edge, free, or {y: [y1, y2, ...]} (m)");
      }
    } else {
      const MapField rm(*f, "root: edge, free, or {y: [y1, y2, ...]} (m)");
      rm.allow_only({"y"});
      const Field yf = rm.require("y");
      const std::vector<Field> ys = yf.items("a list of root point y (m)");
      if (ys.empty()) yf.fail("an empty list; expected at least one root point y (m)");
      for (const Field& y : ys) p.root_points.push_back(in_range(y, -half, half));
    }
  }
  if (auto f = m.find("points")) {
    const MapField pts(*f, "a mapping of point names to [x, y] (platform frame, m)");
    for (const auto& e : pts.entries()) {
      check_name(pts.key(e), e.key, "platform point");
      const std::vector<Field> xy = e.value.items("a deck point [x, y] (m)");
      if (xy.size() != 2) e.value.fail_expected("a deck point [x, y] (m)");
      p.points.push_back({e.key, in_range(xy[0], 0.0, p.length), in_range(xy[1], -half, half)});
    }
  }
  d.generated = std::make_shared<const mesh::Platform>(mesh::make_platform(p));
}

std::vector<std::string> group_names(const mesh::GmshMesh& g, int dim) {
  std::vector<std::string> out;
  for (const auto& pg : g.physical_groups) {
    if (pg.dim == dim) out.push_back(pg.name);
  }
  return out;
}

/// A physical group of dimension `dim` named at `f` (unknown → the groups found).
std::string read_group(const Field& f, const mesh::GmshMesh& g, int dim, const std::string& file) {
  const std::string name = text(f, "a physical group name");
  for (const auto& pg : g.physical_groups) {
    if (pg.name == name && pg.dim == dim) return name;
  }
  std::string found;
  for (const auto& pg : g.physical_groups) {
    found += (found.empty() ? "" : ", ") + pg.name + " (" + std::to_string(pg.dim) + "D)";
  }
  f.fail("'" + name + "' is not a " + std::to_string(dim) + "-dimensional physical group of " +
         file + "; groups found: " + (found.empty() ? "none" : found) + "." +
         did_you_mean(name, group_names(g, dim)));
}

void read_mesh(const std::string& name, const MapField& m, CaseReader& r, MeshDef& d) {
  m.allow_only({"file", "shells", "members"});
  const Field ff = m.require("file");
  const std::string given = text(ff, "a .msh file path");
  const std::filesystem::path path = std::filesystem::path(given).is_absolute()
                                         ? std::filesystem::path(given)
                                         : std::filesystem::path(r.c.file).parent_path() / given;
  d.file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    ff.fail("'" + given + "': no such file (looked for " + d.file +
            "); expected a Gmsh MSH 4.1 file, relative to the case file's folder");
  }
  d.gmsh = std::make_shared<const mesh::GmshMesh>(mesh::read_gmsh(d.file));
  const mesh::GmshMesh& g = *d.gmsh;
  std::vector<std::string> shell_names;
  for (const auto& [n, s] : r.c.shell_sections) shell_names.push_back(n);
  std::set<std::string> used;
  if (auto f = m.find("shells")) {
    for (const Field& item : f->items("a list of {group, section}")) {
      const MapField s(item, "shells {group: SURFACE_GROUP, section: SHELL_SECTION}");
      s.allow_only({"group", "section"});
      MeshDef::Shells sd;
      sd.where = item.where();
      const Field gf = s.require("group");
      sd.group = read_group(gf, g, 2, given);
      if (!used.insert(sd.group).second) gf.fail("'" + sd.group + "' is listed twice");
      sd.section = reference(s.require("section"), shell_names, "shell section");
      d.shells.push_back(sd);
    }
  }
  if (auto f = m.find("members")) {
    for (const Field& item : f->items("a list of {group, section, material, up, offset}")) {
      const MapField s(item, "members {group: CURVE_GROUP, section, material, up, offset}");
      s.allow_only({"group", "section", "material", "up", "offset"});
      MeshDef::Members md;
      md.where = item.where();
      const Field gf = s.require("group");
      md.group = read_group(gf, g, 1, given);
      if (!used.insert(md.group).second) gf.fail("'" + md.group + "' is listed twice");
      md.section = reference(s.require("section"), r.section_names, "section");
      md.material = reference(s.require("material"), r.material_names, "material");
      if (auto of = s.find("offset")) md.offset = vec3(*of, "the offset [dx, dy, dz]", "m");
      const auto uf = s.find("up");
      if (uf) md.up = direction(*uf, "the up direction [x, y, z]").normalized();
      for (Index e : g.element_groups.at(md.group)) {
        const mesh::GmshElement& el = g.elements[e];
        if (el.type != mesh::GmshElementType::line) continue;
        const Vec3 axis = (g.mesh.x(el.nodes[1]) - g.mesh.x(el.nodes[0])).normalized();
        if (md.up.cross(axis).norm() < kParallel) {
          (uf ? *uf : gf)
              .fail(fmt(md.up) + " is parallel to element " + std::to_string(el.tag) +
                    " of group '" + md.group + "' (line " + std::to_string(el.line) + " of " +
                    given + "); expected an up direction not parallel to any of its lines");
        }
      }
      d.members.push_back(md);
    }
  }
  if (d.shells.empty() && d.members.empty()) {
    m.field().fail(
        "a mesh without shells or members; expected at least one of shells: "
        "[{group, section}] or members: [{group, section, material}]");
  }
  (void)name;
}

}  // namespace

void read_shell_sections(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of shell section names to {thickness, material}", true);
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "shell section");
    const MapField m(e.value, "a shell section {thickness: m, material, offset: m, rayleigh}");
    m.allow_only({"thickness", "material", "offset", "rayleigh"});
    ShellSectionDef s;
    s.where = e.key_where;
    s.thickness = positive(m.require("thickness"), "thickness", "m");
    s.material = reference(m.require("material"), r.material_names, "material");
    if (auto of = m.find("offset")) s.offset = number(*of, "m");
    if (auto rf = m.find("rayleigh")) s.rayleigh = read_rayleigh(*rf);
    r.c.shell_sections.emplace(e.key, s);
  }
}

void read_platforms(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of platform names to {length, width, shell, ...}", true);
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "platform");
    PlatformDef d;
    d.where = e.key_where;
    read_platform(e.key, MapField(e.value, "a platform {length, width, shell, ...}"), r, d);
    r.names.add(e.key, {NameKind::region, d.origin, "", e.key_where, all.path_of(e.key)});
    std::set<std::string> points;
    for (const auto& pt : d.params.points) points.insert(pt.name);
    for (const auto& [set, nodes] : d.generated->mesh.sets()) {
      const bool point = points.count(set) > 0;
      const Vec3 x = point ? Vec3(d.origin + d.generated->mesh.x(nodes.front())) : d.origin;
      r.names.add(e.key + "." + set, {point ? NameKind::node : NameKind::node_set, x, "",
                                      e.key_where, all.path_of(e.key) + "." + set});
    }
    r.c.platforms.emplace_back(e.key, std::move(d));
  }
}

void read_meshes(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of mesh names to {file, shells, members}", true);
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "mesh");
    MeshDef d;
    d.where = e.key_where;
    read_mesh(e.key, MapField(e.value, "a mesh {file: path.msh, shells, members}"), r, d);
    r.names.add(e.key, {NameKind::region, Vec3::Zero(), "", e.key_where, all.path_of(e.key)});
    for (const auto& [set, nodes] : d.gmsh->mesh.sets()) {
      const auto named = d.gmsh->mesh.find(set);
      const Vec3 x = named ? d.gmsh->mesh.x(*named) : Vec3::Zero();
      r.names.add(e.key + "." + set, {named ? NameKind::node : NameKind::node_set, x, "",
                                      e.key_where, all.path_of(e.key) + "." + set});
    }
    r.c.meshes.emplace_back(e.key, std::move(d));
  }
}

}  // namespace tmdfe::study::detail
