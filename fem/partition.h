#pragma once
/// \file A model split over the ranks of a distributed solve: the node graph a partitioner
/// reads, and the part of the elements one rank assembles.
#include <vector>

#include "fem/model.h"

namespace tmdfe::fem {

/// Node adjacency in compressed rows: the neighbours of node i are
/// adjacency[offsets[i] .. offsets[i+1]), ascending, without i itself. Two nodes are
/// neighbours when an element or a spring joins them, or a rigid link ties them.
struct NodeGraph {
  std::vector<Index> offsets;
  std::vector<Index> adjacency;
};
NodeGraph node_graph(const Model& model);

/// The model with only the beams, shells, masses, springs and rotors that `node_rank` gives
/// to `rank`: each goes to the rank of its first node (beam n1, shell node 0, spring n1, the
/// mass's or rotor's node). The mesh, rigid links and supports are kept whole. The parts'
/// matrices sum to the model's; reduce them with the Constraints of the whole model (those of
/// a part would drop the DOFs of nodes it does not touch).
Model model_part(const Model& model, const std::vector<int>& node_rank, int rank);

}  // namespace tmdfe::fem
