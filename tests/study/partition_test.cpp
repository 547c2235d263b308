// The pieces of a distributed solve that need no MPI (fem/model_io.h, fem/partition.h), on the
// rig case (beams, shells, springs, masses and rigid links): the model survives its bytes
// exactly, and the parts of any split assemble to the whole model's matrices.
#include <gtest/gtest.h>

#include <string>

#include "fem/assembly.h"
#include "fem/model_io.h"
#include "fem/partition.h"
#include "study/build/build_model.h"
#include "study/case/case.h"

namespace tmdfe {
namespace {

const fem::Model& rig() {
  static const study::BuiltModel m = [] {
    return study::build_model(study::read_case(std::string(TMDFE_SOURCE_DIR) + "/cases/pump_rig.yaml"));
  }();
  return m.model;
}

double max_abs(const SparseMatrix& A) {
  double v = 0;
  for (Index j = 0; j < A.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) v = std::max(v, std::abs(it.value()));
  }
  return v;
}

TEST(ModelBytes, RoundTripGivesTheSameMatricesBitForBit) {
  const fem::Model& m = rig();
  ASSERT_FALSE(m.links.empty());  // the rig has rigid links: Tᵀ A T, not a selection
  ASSERT_FALSE(m.springs.empty());
  const fem::Model back = fem::deserialize_model(fem::serialize_model(m));
  const fem::Constraints c1(m), c2(back);
  ASSERT_EQ(c1.n_reduced(), c2.n_reduced());
  EXPECT_EQ(max_abs(c1.T() - c2.T()), 0.0);
  const fem::GlobalMatrices a = fem::assemble_reduced(m, c1), b = fem::assemble_reduced(back, c2);
  EXPECT_EQ(max_abs(a.K - b.K), 0.0);
  EXPECT_EQ(max_abs(a.M - b.M), 0.0);
  EXPECT_EQ(max_abs(a.C - b.C), 0.0);
  EXPECT_EQ(max_abs(a.Kh - b.Kh), 0.0);
}

TEST(ModelBytes, TruncatedOrForeignBytesAreRefused) {
  const std::string bytes = fem::serialize_model(rig());
  EXPECT_THROW(fem::deserialize_model(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(fem::deserialize_model(bytes + "x"), std::runtime_error);
  EXPECT_THROW(fem::deserialize_model("not a model at all"), std::runtime_error);
}

TEST(NodeGraph, IsSymmetricAndJoinsTheNodesOfEveryElement) {
  const fem::Model& m = rig();
  const fem::NodeGraph g = fem::node_graph(m);
  const auto adjacent = [&](Index a, Index b) {
    const auto first = g.adjacency.begin() + g.offsets[static_cast<std::size_t>(a)];
    const auto last = g.adjacency.begin() + g.offsets[static_cast<std::size_t>(a) + 1];
    return std::binary_search(first, last, b);
  };
  for (Index i = 0; i < m.mesh.n_nodes(); ++i) {
    for (Index k = g.offsets[static_cast<std::size_t>(i)]; k < g.offsets[static_cast<std::size_t>(i) + 1]; ++k) {
      const Index j = g.adjacency[static_cast<std::size_t>(k)];
      EXPECT_NE(i, j);
      EXPECT_TRUE(adjacent(j, i)) << i << " " << j;
    }
  }
  for (const fem::Beam& b : m.beams) EXPECT_TRUE(adjacent(b.n1, b.n2));
  for (const fem::Shell& s : m.shells) EXPECT_TRUE(adjacent(s.nodes[0], s.nodes[2]));
  for (const fem::RigidLink& l : m.links) EXPECT_TRUE(adjacent(l.master, l.slave));
}

TEST(ModelPart, PartsOfAnySplitSumToTheWholeModel) {
  const fem::Model& m = rig();
  const fem::Constraints con(m);
  fem::AssemblyOptions opt;
  opt.which = fem::MatrixSet::stiffness_and_mass();
  const fem::GlobalMatrices whole = fem::assemble_reduced(m, con, opt);
  for (int parts : {1, 2, 3}) {
    std::vector<int> rank(static_cast<std::size_t>(m.mesh.n_nodes()));
    for (std::size_t i = 0; i < rank.size(); ++i) rank[i] = static_cast<int>((i * 7) % parts);
    SparseMatrix K(whole.K.rows(), whole.K.cols()), M = K;
    std::size_t elements = 0;
    for (int r = 0; r < parts; ++r) {
      const fem::Model p = fem::model_part(m, rank, r);
      elements += p.beams.size() + p.shells.size() + p.masses.size() + p.springs.size();
      const fem::GlobalMatrices a = fem::assemble_reduced(p, con, opt);
      K += a.K;
      M += a.M;
    }
    EXPECT_EQ(elements, m.beams.size() + m.shells.size() + m.masses.size() + m.springs.size());
    EXPECT_LT(max_abs(K - whole.K), 1e-12 * max_abs(whole.K)) << parts << " parts";
    EXPECT_LT(max_abs(M - whole.M), 1e-12 * max_abs(whole.M)) << parts << " parts";
    // a part alone is not the whole (the test could fail)
    if (parts > 1) {
      const fem::GlobalMatrices a = fem::assemble_reduced(fem::model_part(m, rank, 0), con, opt);
      EXPECT_GT(max_abs(a.K - whole.K), 1e-3 * max_abs(whole.K));
    }
  }
}

}  // namespace
}  // namespace tmdfe
