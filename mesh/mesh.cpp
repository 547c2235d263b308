#include "mesh/mesh.h"

#include "common/error.h"

namespace tmdfe::mesh {

Index Mesh::add_node(const Vec3& x, const std::string& name) {
  const Index id = n_nodes();
  coords_.push_back(x);
  names_.push_back(name);
  if (!name.empty()) {
    TMDFE_ASSERT(!by_name_.count(name));
    by_name_[name] = id;
  }
  return id;
}

std::string Mesh::node_label(Index node) const {
  TMDFE_ASSERT(node >= 0 && node < n_nodes());
  return names_[node].empty() ? "#" + std::to_string(node) : names_[node];
}

std::optional<Index> Mesh::find(const std::string& name) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

void Mesh::add_alias(const std::string& name, Index node) {
  TMDFE_ASSERT(node >= 0 && node < n_nodes());
  TMDFE_ASSERT(!name.empty() && !by_name_.count(name));
  by_name_[name] = node;
  if (names_[node].empty()) names_[node] = name;
}

void Mesh::add_set(const std::string& name, std::vector<Index> nodes) {
  sets_[name] = std::move(nodes);
}

const std::vector<Index>* Mesh::find_set(const std::string& name) const {
  auto it = sets_.find(name);
  return it == sets_.end() ? nullptr : &it->second;
}

}  // namespace tmdfe::mesh
