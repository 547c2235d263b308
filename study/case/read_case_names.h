#pragma once
/// \file The names a case defines (nodes, bodies, body points, node sets) and the checked
/// resolution of a point reference ("A", "pump", "pump.m1", a set name, "ground").
#include <map>
#include <string>
#include <vector>

#include "common/types.h"
#include "study/case/case.h"
#include "study/case/read_case_yaml.h"

namespace tmdfe::study::detail {

/// region: a platform or a Gmsh mesh (a group of shells, for pressure loads).
enum class NameKind { node, body, body_point, node_set, region };

struct NameInfo {
  NameKind kind = NameKind::node;
  Vec3 x = Vec3::Zero();  ///< position (body: CG); unused for sets
  std::string body;       ///< owning body of a body point, or the body itself
  SourceLocation where;   ///< the defining key
  std::string path;       ///< its key path, e.g. "nodes.A"
};

/// Where a reference is used; decides which kinds it may name.
enum class RefUse { member_end, point_mass, mount, support, set_entry, load, output, shells };

class NameTable {
 public:
  /// Registers a node, body or node set; a name already used → InputError at whichever of
  /// the two definitions comes later in the file.
  void add(const std::string& name, const NameInfo& info);
  /// Registers "body.point" (unique by construction: a point name has no '.').
  void add_body_point(const std::string& body, const std::string& point, const Vec3& x,
                      const SourceLocation& where, const std::string& path);
  const NameInfo* find(const std::string& name) const;

  /// A point reference at `f`; "ground" only for RefUse::mount (then `ground` is set and
  /// the returned info is null). Throws at `f` on anything unknown or not allowed there.
  const NameInfo* resolve(const Field& f, RefUse use, PointRef& ref, bool* ground = nullptr) const;

 private:
  std::vector<std::string> names_of(std::initializer_list<NameKind> kinds) const;
  std::map<std::string, NameInfo> table_;
  std::vector<std::string> order_;  ///< definition order, for messages
};

}  // namespace tmdfe::study::detail
