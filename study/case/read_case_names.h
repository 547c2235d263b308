#pragma once
/// \file The names a case defines (nodes, bodies, body points, node sets) and the checked
/// resolution of a point reference ("A", "pump", "pump.m1", a set name, "ground").
/// A platform's names ("deck.m1", "deck.root") follow from its parameters, but its points'
/// positions only from its mesh; a Gmsh mesh's names ("plate.root") exist only once its file
/// is read. Both are completed when the model is built (check_mesh_references).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/types.h"
#include "study/case/case.h"
#include "study/case/read_case_yaml.h"

namespace tmdfe::study::detail {

/// region: a platform or a Gmsh mesh (a group of shells, for pressure loads); unmeshed: a
/// name inside a mesh not read yet (node or node set, position unknown).
enum class NameKind { node, body, body_point, node_set, region, unmeshed };

struct NameInfo {
  NameKind kind = NameKind::node;
  Vec3 x = Vec3::Zero();  ///< position (body: CG); unused for sets
  std::string body;       ///< owning body of a body point, or the body itself
  SourceLocation where;   ///< the defining key
  std::string path;       ///< its key path, e.g. "nodes.A"
};

/// Where a reference is used; decides which kinds it may name.
enum class RefUse { member_end, point_mass, mount, support, set_entry, load, output, shells };

/// A reference into a region that was not meshed when it was read, as written.
struct RegionReference {
  std::string name;
  SourceLocation where;
  std::string path;
  RefUse use;
};

class NameTable {
 public:
  /// Registers a node, body or node set; a name already used → InputError at whichever of
  /// the two definitions comes later in the file.
  void add(const std::string& name, const NameInfo& info);
  /// Registers "body.point" (unique by construction: a point name has no '.').
  void add_body_point(const std::string& body, const std::string& point, const Vec3& x,
                      const SourceLocation& where, const std::string& path);
  /// Registers a name whose position is known only once its platform is meshed.
  void add_unplaced(const std::string& name, const NameInfo& info);
  /// The position of a name registered by add_unplaced.
  void place(const std::string& name, const Vec3& x);
  /// Whether the position of a resolved name is known.
  bool placed(const std::string& name) const;
  /// Registers a mesh whose own names are not known until its file is read.
  void add_unmeshed_region(const std::string& name, const NameInfo& info);
  /// The names of a region once meshed, listed right after the region (definition order).
  void add_region_names(const std::string& region,
                        const std::vector<std::pair<std::string, NameInfo>>& names);
  const NameInfo* find(const std::string& name) const;

  /// A point reference at `f`; "ground" only for RefUse::mount (then `ground` is set and
  /// the returned info is null). Throws at `f` on anything unknown or not allowed there.
  /// A name inside an unmeshed region is kept in deferred() and gives an info of kind
  /// unmeshed.
  const NameInfo* resolve(const Field& f, RefUse use, PointRef& ref, bool* ground = nullptr) const;
  /// The same for a name given at `where` under key `path`.
  const NameInfo* resolve(const std::string& name, const SourceLocation& where,
                          const std::string& path, RefUse use, PointRef& ref,
                          bool* ground = nullptr) const;
  /// The references resolve() could not check yet, in the order they were read.
  const std::vector<RegionReference>& deferred() const { return deferred_; }

 private:
  std::vector<std::string> names_of(std::initializer_list<NameKind> kinds) const;
  /// "body.point", or a name inside a platform or mesh ("deck.m1"); `dot` is the first '.'.
  const NameInfo* resolve_point(const std::string& name, std::size_t dot,
                                const SourceLocation& where, const std::string& path,
                                RefUse use) const;
  std::map<std::string, NameInfo> table_;
  std::vector<std::string> order_;  ///< definition order, for messages
  std::set<std::string> unplaced_;  ///< names whose position is not known yet
  std::set<std::string> unmeshed_;  ///< regions whose names are not known yet
  /// Filled by the (logically const) resolve: a note for later, not part of the names.
  mutable std::vector<RegionReference> deferred_;
};

}  // namespace tmdfe::study::detail
