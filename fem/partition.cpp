#include "fem/partition.h"

#include <algorithm>

namespace tmdfe::fem {

NodeGraph node_graph(const Model& model) {
  const Index n = model.mesh.n_nodes();
  std::vector<std::vector<Index>> nb(static_cast<std::size_t>(n));
  const auto join = [&](const Index* nodes, int k) {
    for (int a = 0; a < k; ++a) {
      for (int b = 0; b < k; ++b) {
        if (a != b && nodes[a] >= 0 && nodes[b] >= 0) {
          nb[static_cast<std::size_t>(nodes[a])].push_back(nodes[b]);
        }
      }
    }
  };
  for (const Beam& e : model.beams) {
    const Index v[2] = {e.n1, e.n2};
    join(v, 2);
  }
  for (const Shell& e : model.shells) join(e.nodes.data(), e.n_nodes());
  for (const Spring& e : model.springs) {
    const Index v[2] = {e.n1, e.n2};
    join(v, 2);
  }
  for (const RigidLink& e : model.links) {
    const Index v[2] = {e.master, e.slave};
    join(v, 2);
  }
  NodeGraph g;
  g.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Index i = 0; i < n; ++i) {
    auto& l = nb[static_cast<std::size_t>(i)];
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    g.offsets[static_cast<std::size_t>(i) + 1] =
        g.offsets[static_cast<std::size_t>(i)] + static_cast<Index>(l.size());
  }
  g.adjacency.reserve(static_cast<std::size_t>(g.offsets.back()));
  for (const auto& l : nb) g.adjacency.insert(g.adjacency.end(), l.begin(), l.end());
  return g;
}

Model model_part(const Model& model, const std::vector<int>& node_rank, int rank) {
  const auto mine = [&](Index node) { return node_rank[static_cast<std::size_t>(node)] == rank; };
  Model p;
  p.mesh = model.mesh;
  p.links = model.links;
  p.fixed = model.fixed;
  for (const Beam& e : model.beams) {
    if (mine(e.n1)) p.beams.push_back(e);
  }
  for (const Shell& e : model.shells) {
    if (mine(e.nodes[0])) p.shells.push_back(e);
  }
  for (const PointMass& e : model.masses) {
    if (mine(e.node)) p.masses.push_back(e);
  }
  for (const Spring& e : model.springs) {
    if (mine(e.n1)) p.springs.push_back(e);
  }
  for (const Rotor& e : model.rotors) {
    if (mine(e.node)) p.rotors.push_back(e);
  }
  return p;
}

}  // namespace tmdfe::fem
