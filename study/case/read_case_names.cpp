#include "study/case/read_case_names.h"

#include <algorithm>

namespace tmdfe::study::detail {

namespace {

std::string kind_name(NameKind k) {
  switch (k) {
    case NameKind::node:
      return "node";
    case NameKind::body:
      return "body";
    case NameKind::body_point:
      return "body point";
    case NameKind::node_set:
      return "node set";
    case NameKind::region:
      return "platform or mesh";
    case NameKind::unmeshed:
      return "node or node set";
  }
  return "name";
}

std::string expected_kinds(RefUse use) {
  switch (use) {
    case RefUse::support:
      return "node, body, body point or node set";
    case RefUse::mount:
      return "node, body, body point or 'ground'";
    case RefUse::shells:
      return "platform, mesh or node set";
    default:
      return "node, body or body point";
  }
}

/// Within one file by position; across files (an included file, read after the case) `a`,
/// the definition being added, is the later one.
bool later(const SourceLocation& a, const SourceLocation& b) {
  if (a.file != b.file) return true;
  return a.line != b.line ? a.line > b.line : a.column > b.column;
}

[[noreturn]] void fail_at(const SourceLocation& where, const std::string& path,
                          const std::string& what) {
  if (path.empty()) throw InputError(where.str() + ": " + what);
  throw InputError(where, path, what);
}

}  // namespace

void NameTable::add(const std::string& name, const NameInfo& info) {
  if (const auto it = table_.find(name); it != table_.end()) {
    const NameInfo& old = it->second;
    const bool info_later = later(info.where, old.where);
    const NameInfo& here = info_later ? info : old;
    const NameInfo& there = info_later ? old : info;
    fail_at(here.where, here.path,
            "'" + name + "' is already the name of a " + kind_name(there.kind) + " (" + there.path +
                (there.where.file == here.where.file
                     ? " at line " + std::to_string(there.where.line)
                     : " at " + there.where.str()) +
                "); node, body and node set names must all be different");
  }
  table_.emplace(name, info);
  order_.push_back(name);
}

void NameTable::add_body_point(const std::string& body, const std::string& point, const Vec3& x,
                               const SourceLocation& where, const std::string& path) {
  const std::string name = body + "." + point;
  table_.emplace(name, NameInfo{NameKind::body_point, x, body, where, path});
  order_.push_back(name);
}

void NameTable::add_unplaced(const std::string& name, const NameInfo& info) {
  add(name, info);
  unplaced_.insert(name);
}

void NameTable::place(const std::string& name, const Vec3& x) {
  TMDFE_ASSERT(unplaced_.erase(name) == 1);
  table_.at(name).x = x;
}

bool NameTable::placed(const std::string& name) const {
  const std::size_t dot = name.find('.');
  return !unplaced_.count(name) &&
         !(dot != std::string::npos && unmeshed_.count(name.substr(0, dot)));
}

void NameTable::add_unmeshed_region(const std::string& name, const NameInfo& info) {
  add(name, info);
  unmeshed_.insert(name);
}

void NameTable::add_region_names(const std::string& region,
                                 const std::vector<std::pair<std::string, NameInfo>>& names) {
  auto at = std::find(order_.begin(), order_.end(), region);
  TMDFE_ASSERT(at != order_.end() && unmeshed_.erase(region) == 1);
  for (const auto& [name, info] : names) {
    table_.emplace(name, info);
    at = order_.insert(std::next(at), name);
  }
}

const NameInfo* NameTable::find(const std::string& name) const {
  const auto it = table_.find(name);
  return it == table_.end() ? nullptr : &it->second;
}

std::vector<std::string> NameTable::names_of(std::initializer_list<NameKind> kinds) const {
  std::vector<std::string> out;
  for (const std::string& n : order_) {
    if (std::find(kinds.begin(), kinds.end(), table_.at(n).kind) != kinds.end()) out.push_back(n);
  }
  return out;
}

const NameInfo* NameTable::resolve_point(const std::string& name, std::size_t dot,
                                         const SourceLocation& where, const std::string& path,
                                         RefUse use) const {
  const std::string body = name.substr(0, dot), point = name.substr(dot + 1);
  if (point.find('.') != std::string::npos || body.empty() || point.empty()) {
    fail_at(where, path,
            "'" + name + "'; expected a " + expected_kinds(use) +
                " name (a body point is written body.point)");
  }
  const NameInfo* b = find(body);
  if (b && b->kind == NameKind::region) {
    std::vector<std::string> names;
    for (const std::string& n : order_) {
      if (n.rfind(body + ".", 0) == 0 && table_.at(n).kind != NameKind::body_point) {
        names.push_back(n);
      }
    }
    fail_at(where, path,
            "'" + name + "': " + kind_name(b->kind) + " '" + body + "' defines no node or set '" +
                point + "'" + known_list(name, names, "its names", "it defines none"));
  }
  if (!b || b->kind != NameKind::body) {
    const std::string what =
        b ? " is a " + kind_name(b->kind) + ", not a body" : " is not a known body";
    fail_at(where, path,
            "'" + name + "': '" + body + "'" + what +
                known_list(body, names_of({NameKind::body}), "known bodies",
                           "the case defines no bodies"));
  }
  if (const NameInfo* p = find(name)) return p;
  std::vector<std::string> points;
  for (const std::string& n : names_of({NameKind::body_point})) {
    if (table_.at(n).body == body) points.push_back(n.substr(dot + 1));
  }
  fail_at(where, path,
          "'" + name + "': body '" + body + "' has no point '" + point + "'" +
              known_list(point, points, "its points", "it defines no points"));
}

const NameInfo* NameTable::resolve(const Field& f, RefUse use, PointRef& ref, bool* ground) const {
  return resolve(text(f, "a " + expected_kinds(use) + " name"), f.where(), f.path(), use, ref,
                 ground);
}

const NameInfo* NameTable::resolve(const std::string& name, const SourceLocation& where,
                                   const std::string& path, RefUse use, PointRef& ref,
                                   bool* ground) const {
  ref.where = where;
  ref.name = name;
  if (ground) *ground = false;
  if (name == "ground") {
    if (use == RefUse::mount && ground) {
      *ground = true;
      return nullptr;
    }
    fail_at(where, path,
            "'ground' is only allowed in mounts.between (a mount to ground); expected a " +
                expected_kinds(use));
  }
  if (const std::size_t dot = name.find('.');
      dot != std::string::npos && unmeshed_.count(name.substr(0, dot))) {
    static const NameInfo unmeshed{NameKind::unmeshed, Vec3::Zero(), "", {}, ""};
    deferred_.push_back({name, where, path, use});
    return &unmeshed;
  }

  // Platform and mesh names ("deck.m1", "plat.root") contain a dot too: a name defined
  // whole takes precedence over the body.point reading.
  const NameInfo* whole = find(name);
  if (use == RefUse::shells) {
    if (whole && (whole->kind == NameKind::region || whole->kind == NameKind::node_set)) {
      return whole;
    }
    fail_at(where, path,
            "'" + name + "' is not a known " + expected_kinds(use) +
                known_list(name, names_of({NameKind::region, NameKind::node_set}), "known",
                           "the case defines none"));
  }
  if (whole && whole->kind == NameKind::region) {
    fail_at(where, path,
            "'" + name + "' is a platform or mesh; expected a " + expected_kinds(use) +
                " (a platform's or mesh's points are written NAME.POINT)");
  }
  const std::size_t dot = name.find('.');
  if (dot != std::string::npos && !(whole && whole->kind != NameKind::body_point)) {
    return resolve_point(name, dot, where, path, use);
  }

  const NameInfo* info = find(name);
  if (info && info->kind == NameKind::node_set && use != RefUse::support) {
    fail_at(where, path,
            "'" + name + "' is a node set; expected a single " + expected_kinds(use) +
                " here (node sets are allowed in supports[].nodes only)");
  }
  if (!info) {
    std::vector<std::string> candidates =
        use == RefUse::support
            ? names_of({NameKind::node, NameKind::body, NameKind::body_point, NameKind::node_set})
            : names_of({NameKind::node, NameKind::body, NameKind::body_point});
    fail_at(where, path,
            "'" + name + "' is not a known " +
                (use == RefUse::support ? expected_kinds(use) : "node, body or body point") +
                known_list(name, candidates, "known", "the case defines none"));
  }
  return info;
}

}  // namespace tmdfe::study::detail
