/// \file Readers for what refers to points: node sets, members, supports, point masses,
/// mounts.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "study/case/case_keys.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

/// Below this length (m) a member counts as zero.
constexpr double kTinyLength = 1e-9;
/// |cos| of the angle above which a mount frame's x and z are not orthogonal.
constexpr double kOrthogonal = 1e-4;

const char* const kDofNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

/// Stiffness or damping values: 3 (translational; rotational ones are 0) or 6, all >= 0.
Vec6 six_values(const Field& f, const char* what, const char* units) {
  const std::vector<double> v = numbers(f, {3, 6}, what, units);
  const std::vector<Field> items = f.items(what);
  Vec6 out = Vec6::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(v[i] >= 0)) items[i].fail_expected(std::string(">= 0 (") + units + ")");
    out(static_cast<Eigen::Index>(i)) = v[i];
  }
  return out;
}

Mat3 read_frame(const Field& f) {
  const MapField m(f, "local axes {x: [..], z: [..]}");
  m.allow_only(keys::names("frame"));
  const Field xf = m.require("x"), zf = m.require("z");
  const Vec3 x = direction(xf, "the local x axis [x, y, z]").normalized();
  const Vec3 z = direction(zf, "the local z axis [x, y, z]").normalized();
  if (std::abs(x.dot(z)) > kOrthogonal) {
    const double deg = std::acos(std::clamp(x.dot(z), -1.0, 1.0)) * 180 / std::numbers::pi;
    zf.fail(fmt(vec3(zf, "", "")) + " is at " + fmt(deg) + " degrees to frame.x " +
            fmt(vec3(xf, "", "")) + "; expected a local z axis orthogonal to x");
  }
  // Keep x; y = z × x; re-orthogonalise z = x × y so the rows are exactly orthonormal.
  const Vec3 y = z.cross(x).normalized();
  Mat3 frame;
  frame.row(0) = x;
  frame.row(1) = y;
  frame.row(2) = x.cross(y);
  return frame;
}

/// {box: {min, max, tolerance}} or {plane: {point, normal, tolerance}} (m).
NodeSelectionDef read_selection(const Field& f) {
  const MapField m(f, "a node selection {box: {min, max, tolerance}} or "
                      "{plane: {point, normal, tolerance}}");
  m.allow_only(keys::names("node_selection"));
  if (m.entries().size() != 1) {
    m.field().fail("expected exactly one of box: {min, max, tolerance} or "
                   "plane: {point, normal, tolerance}");
  }
  NodeSelectionDef d;
  d.where = f.where();
  d.key_path = f.path();
  const auto tolerance = [&](const MapField& s) {
    if (auto tf = s.find("tolerance")) d.tolerance = non_negative(*tf, "tolerance", "m");
  };
  if (auto bf = m.find("box")) {
    const MapField b(*bf, "a box {min: [x, y, z], max: [x, y, z], tolerance: m}");
    b.allow_only(keys::names("box"));
    d.kind = NodeSelectionDef::Kind::box;
    d.min = vec3(b.require("min"), "the lower corner [x, y, z]", "m");
    const Field maxf = b.require("max");
    d.max = vec3(maxf, "the upper corner [x, y, z]", "m");
    if (!(d.min.array() <= d.max.array()).all()) {
      maxf.fail(fmt(d.max) + " is below min " + fmt(d.min) +
                " in some coordinate; expected max >= min in x, y and z");
    }
    tolerance(b);
  } else {
    const MapField p(*m.find("plane"),
                     "a plane {point: [x, y, z], normal: [x, y, z], tolerance: m}");
    p.allow_only(keys::names("plane"));
    d.kind = NodeSelectionDef::Kind::plane;
    d.point = vec3(p.require("point"), "a point of the plane [x, y, z]", "m");
    d.normal = direction(p.require("normal"), "the plane normal [x, y, z]").normalized();
    tolerance(p);
  }
  return d;
}

}  // namespace

void read_node_sets(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of set names to lists of node names", true);
  // Register every set first so an entry naming another set gets the right message.
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "node set");
    r.names.add(e.key, {NameKind::node_set, Vec3::Zero(), "", e.key_where, all.path_of(e.key)});
  }
  for (const auto& e : all.entries()) {
    if (e.value.is_map()) {
      r.c.node_selections.emplace(e.key, read_selection(e.value));
      continue;
    }
    const std::vector<Field> items =
        e.value.items("a list of node, body or body point names, e.g. [A, pump.m1]");
    if (items.empty()) e.value.fail("an empty list; expected at least one node");
    std::vector<PointRef> refs;
    for (const Field& item : items) {
      PointRef ref;
      r.names.resolve(item, RefUse::set_entry, ref);
      for (const PointRef& other : refs) {
        if (other.name == ref.name) {
          item.fail("'" + ref.name + "' is listed twice; expected each node once");
        }
      }
      refs.push_back(ref);
    }
    r.c.node_sets.emplace(e.key, std::move(refs));
  }
}

void read_members(const Field& f, CaseReader& r) {
  if (f.is_null()) return;
  std::map<std::string, int> names;  // name → line
  for (const Field& item : f.items("a list of members [{from, to, section, material}, ...]")) {
    const MapField m(item, "a member {from, to, section, material, elements, up, name, rayleigh}");
    m.allow_only(keys::names("member"));
    MemberDef d;
    d.where = item.where();
    if (auto nf = m.find("name")) {
      d.name = text(*nf, "a member name");
      if (!is_valid_name(d.name)) {
        nf->fail("'" + d.name + "'; expected a name of letters, digits, '_' and '-'");
      }
      if (auto [it, fresh] = names.emplace(d.name, nf->where().line); !fresh) {
        nf->fail("'" + d.name + "' is already the name of the member at line " +
                 std::to_string(it->second) + "; expected unique member names");
      }
    }
    const Field from = m.require("from"), to = m.require("to");
    const NameInfo* a = r.names.resolve(from, RefUse::member_end, d.from);
    const NameInfo* b = r.names.resolve(to, RefUse::member_end, d.to);
    if (d.from.name == d.to.name) {
      to.fail("'" + d.to.name + "' is also the member's 'from'; expected two different ends");
    }
    // An end inside a platform or mesh has no position before it is meshed.
    const bool placed = r.names.placed(d.from.name) && r.names.placed(d.to.name);
    MemberCheck check;
    check.member = r.c.members.size();
    check.after_refs = r.names.deferred().size();
    check.to_where = to.where();
    check.to_path = to.path();
    if (placed) check_member_length(d, *a, *b, to.where(), to.path());
    d.section = reference(m.require("section"), r.section_names, "section");
    d.material = reference(m.require("material"), r.material_names, "material");
    if (auto ef = m.find("elements")) {
      d.elements = integer(*ef);
      if (d.elements < 1) ef->fail_expected("an integer >= 1");
    }
    if (auto uf = m.find("up")) {
      d.up = direction(*uf, "the up direction [x, y, z]");
      d.up_given = true;
      check.up_where = uf->where();
      check.up_path = uf->path();
      if (placed) check_member_up(d, *a, *b, check.up_where, check.up_path);
    }
    if (!d.up_given && placed) d.up = default_member_up(b->x - a->x);
    if (auto rf = m.find("rayleigh")) d.rayleigh = read_rayleigh(*rf);
    if (!placed) r.member_checks.push_back(check);
    r.c.members.push_back(d);
  }
}

void check_member_length(const MemberDef& d, const NameInfo& a, const NameInfo& b,
                         const SourceLocation& to_where, const std::string& to_path) {
  if ((b.x - a.x).norm() < kTinyLength) {
    throw InputError(to_where, to_path,
                     "'" + d.to.name + "' is at " + fmt(b.x) + ", the position of 'from' '" +
                         d.from.name + "'; expected a member of length > 0");
  }
}

void check_member_up(const MemberDef& d, const NameInfo& a, const NameInfo& b,
                     const SourceLocation& up_where, const std::string& up_path) {
  const Vec3 e = (b.x - a.x).normalized();
  if (d.up.normalized().cross(e).norm() < kParallelSine) {
    throw InputError(up_where, up_path,
                     fmt(d.up) + " is parallel to the member ('" + d.from.name + "' -> '" +
                         d.to.name + "', direction " + fmt(e) +
                         "); expected an up direction not parallel to the member");
  }
}

void read_supports(const Field& f, CaseReader& r) {
  if (f.is_null()) return;
  for (const Field& item : f.items("a list of supports [{nodes: [..], fix: all}, ...]")) {
    const MapField m(item, "a support {nodes: [..], fix: all | [ux, uy, uz, rx, ry, rz]}");
    m.allow_only(keys::names("support"));
    SupportDef d;
    d.where = item.where();
    const Field nf = m.require("nodes");
    const std::vector<Field> nodes =
        nf.items("a list of node, body, body point or node set names, e.g. [A, root]");
    if (nodes.empty()) nf.fail("an empty list; expected at least one node");
    for (const Field& n : nodes) {
      PointRef ref;
      r.names.resolve(n, RefUse::support, ref);
      d.nodes.push_back(ref);
    }
    const Field ff = m.require("fix");
    const std::string rule = "all, or a list of ux, uy, uz, rx, ry, rz";
    if (ff.is_scalar()) {
      if (ff.node().Scalar() != "all") ff.fail_expected(rule);
      d.fix.fill(true);
    } else {
      const std::vector<Field> dofs = ff.items(rule);
      if (dofs.empty()) ff.fail("an empty list; expected " + rule);
      const std::vector<std::string> known(std::begin(kDofNames), std::end(kDofNames));
      for (const Field& dof : dofs) {
        const std::string s = text(dof, "a DOF name (ux, uy, uz, rx, ry, rz)");
        const auto it = std::find(known.begin(), known.end(), s);
        if (it == known.end()) {
          dof.fail("'" + s + "'; expected one of ux, uy, uz, rx, ry, rz." + did_you_mean(s, known));
        }
        bool& fixed = d.fix[static_cast<std::size_t>(it - known.begin())];
        if (fixed) dof.fail("'" + s + "' is listed twice; expected each DOF once");
        fixed = true;
      }
    }
    r.c.supports.push_back(d);
  }
}

void read_point_masses(const Field& f, CaseReader& r) {
  if (f.is_null()) return;
  for (const Field& item : f.items("a list of point masses [{node, mass}, ...]")) {
    const MapField m(item, "a point mass {node, mass, inertia, offset}");
    m.allow_only(keys::names("point_mass"));
    PointMassDef d;
    d.where = item.where();
    r.names.resolve(m.require("node"), RefUse::point_mass, d.node);
    d.mass = positive(m.require("mass"), "mass", "kg");
    if (auto inf = m.find("inertia")) d.inertia = read_inertia(*inf);
    if (auto of = m.find("offset")) d.offset = vec3(*of, "the offset [dx, dy, dz]", "m");
    r.c.point_masses.push_back(d);
  }
}

void read_mounts(const Field& f, CaseReader& r) {
  if (f.is_null()) return;
  for (const Field& item : f.items("a list of mounts [{between: [a, b], k: [..]}, ...]")) {
    const MapField m(item, "a mount {between, k, c, loss_factor, frame, location}");
    m.allow_only(keys::names("mount"));
    MountDef d;
    d.where = item.where();
    const Field bf = m.require("between");
    const std::string rule = "two point names [a, b], or [a, ground] for a mount to ground";
    if (!bf.is_list() || bf.node().size() != 2) bf.fail_expected(rule);
    const std::vector<Field> ends = bf.items(rule);
    PointRef p[2];
    bool ground[2];
    const NameInfo* info[2];
    for (int i = 0; i < 2; ++i) info[i] = r.names.resolve(ends[i], RefUse::mount, p[i], &ground[i]);
    if (ground[0] && ground[1]) {
      ends[1].fail("'ground' twice; expected at least one point of the model");
    }
    if (!ground[0] && !ground[1]) {
      if (p[0].name == p[1].name) {
        ends[1].fail("'" + p[1].name +
                     "' is also the mount's first point; expected two "
                     "different points (or ground)");
      }
      if (!info[0]->body.empty() && info[0]->body == info[1]->body) {
        ends[1].fail("'" + p[1].name + "' and '" + p[0].name + "' are both on body '" +
                     info[0]->body +
                     "', which is rigid; expected points of two different "
                     "bodies or of a body and the structure");
      }
    }
    d.a = ground[0] ? p[1] : p[0];
    if (!ground[0] && !ground[1]) d.b = p[1];
    const Field kf = m.require("k");
    d.k = six_values(kf, "[kx, ky, kz] or [kx, ky, kz, krx, kry, krz]", "N/m, N*m/rad");
    if (!(d.k.maxCoeff() > 0)) {
      kf.fail(
          "all zero; expected at least one stiffness > 0 (a mount without stiffness "
          "connects nothing)");
    }
    if (auto cf = m.find("c")) {
      d.c = six_values(*cf, "[cx, cy, cz] or [cx, cy, cz, crx, cry, crz]", "N*s/m, N*m*s/rad");
    }
    if (auto lf = m.find("loss_factor")) {
      d.loss_factor = plausible(*lf, "loss_factor", "", kLossFactor);
    }
    if (auto ff = m.find("frame")) d.frame = read_frame(*ff);
    if (auto lf = m.find("location")) d.location = vec3(*lf, "the spring location [x, y, z]", "m");
    r.c.mounts.push_back(d);
  }
}

}  // namespace tmdfe::study::detail
