#pragma once
/// \file Node coordinates, named nodes and named node sets. Elements live in fem::Model;
/// the mesh only knows geometry and names.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/types.h"

namespace tmdfe::mesh {

class Mesh {
 public:
  /// Adds a node at x (m). `name` may be empty for generated nodes. Returns its index.
  Index add_node(const Vec3& x, const std::string& name = {});
  Index n_nodes() const { return static_cast<Index>(coords_.size()); }
  const Vec3& x(Index node) const { return coords_[node]; }
  /// Moves a node (m), e.g. a model parameter that changes a length (fem/parameters.h).
  void set_x(Index node, const Vec3& x) { coords_[node] = x; }
  const std::vector<Vec3>& coordinates() const { return coords_; }
  /// Name of a node: its given name, or "#<index>" for generated nodes.
  std::string node_label(Index node) const;
  std::optional<Index> find(const std::string& name) const;
  /// Gives an existing node one more name (found by `find`); a node without a name takes it
  /// as its label too. The name must be new.
  void add_alias(const std::string& name, Index node);

  void add_set(const std::string& name, std::vector<Index> nodes);
  const std::vector<Index>* find_set(const std::string& name) const;
  const std::map<std::string, std::vector<Index>>& sets() const { return sets_; }

 private:
  std::vector<Vec3> coords_;
  std::vector<std::string> names_;
  std::map<std::string, Index> by_name_;
  std::map<std::string, std::vector<Index>> sets_;
};

}  // namespace tmdfe::mesh
