// Node selection on a small grid whose nodes are added in scrambled order, so "ascending
// index" differs from "ascending position" and a sort by the wrong key shows.
#include "mesh/select.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tmdfe::mesh {
namespace {

/// 4 × 3 grid of nodes at (i, j, 0), i = 0..3, j = 0..2, added with a scrambled index.
/// Returns the mesh; index_of[i][j] gives the node of (i, j).
struct Grid {
  Mesh mesh;
  Index index_of[4][3];
};

Grid make_grid() {
  Grid g;
  // A fixed permutation of the 12 positions (seedless: written out).
  const int order[12] = {7, 2, 11, 0, 5, 9, 3, 10, 1, 6, 8, 4};
  for (int k : order) {
    const int i = k % 4, j = k / 4;
    g.index_of[i][j] = g.mesh.add_node(Vec3(i, j, 0));
  }
  return g;
}

TEST(Select, BoxWithToleranceInAscendingIndexOrder) {
  const Grid g = make_grid();
  // [0.5, 2.5] × [−1, 1] holds (1,0), (2,0), (1,1), (2,1).
  const auto in = nodes_in_box(g.mesh, Vec3(0.5, -1, -1), Vec3(2.5, 1, 1), 0.0);
  std::vector<Index> expected = {g.index_of[1][0], g.index_of[2][0], g.index_of[1][1],
                                 g.index_of[2][1]};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(in, expected);
  // A box edge 0.1 short of x = 3 misses it at tol 0.05 and catches it at tol 0.1.
  EXPECT_EQ(nodes_in_box(g.mesh, Vec3(2.9, 0, 0), Vec3(2.9, 0, 0), 0.05).size(), 0u);
  EXPECT_EQ(nodes_in_box(g.mesh, Vec3(2.9, 0, 0), Vec3(2.9, 0, 0), 0.1 + 1e-12),
            std::vector<Index>{g.index_of[3][0]});
}

TEST(Select, BoxRestrictedToCandidates) {
  const Grid g = make_grid();
  const std::vector<Index> cand = {g.index_of[0][0], g.index_of[3][2], g.index_of[0][0]};
  EXPECT_EQ(nodes_in_box(g.mesh, Vec3(-1, -1, -1), Vec3(1, 1, 1), 0.0, &cand),
            std::vector<Index>{g.index_of[0][0]});
}

TEST(Select, PlaneWithUnnormalisedNormal) {
  const Grid g = make_grid();
  // x + y = 2: (2,0), (1,1), (0,2).
  const auto on = nodes_on_plane(g.mesh, Vec3(2, 0, 0), Vec3(3, 3, 0), 1e-9);
  std::vector<Index> expected = {g.index_of[2][0], g.index_of[1][1], g.index_of[0][2]};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(on, expected);
  // Nodes with i + j = 1 or 3 lie 1/√2 = 0.7071 from that plane: outside tol 0.70 (3
  // nodes), inside 0.71 (3 + 2 + 3 nodes).
  EXPECT_EQ(nodes_on_plane(g.mesh, Vec3(2, 0, 0), Vec3(1, 1, 0), 0.70).size(), 3u);
  EXPECT_EQ(nodes_on_plane(g.mesh, Vec3(2, 0, 0), Vec3(1, 1, 0), 0.71).size(), 8u);
}

TEST(Select, NearestNodeAndDistance) {
  const Grid g = make_grid();
  const NearestNode n = nearest_node(g.mesh, Vec3(0.9, 1.2, 0.0));
  EXPECT_EQ(n.node, g.index_of[1][1]);
  EXPECT_NEAR(n.distance, std::sqrt(0.01 + 0.04), 1e-15);
  // Equidistant from (1,1) and (2,1): the lower index wins.
  const NearestNode tie = nearest_node(g.mesh, Vec3(1.5, 1.0, 0.0));
  EXPECT_EQ(tie.node, std::min(g.index_of[1][1], g.index_of[2][1]));
  // Restricted to the x = 3 column.
  const std::vector<Index> col = {g.index_of[3][0], g.index_of[3][1], g.index_of[3][2]};
  NearestOptions opt;
  opt.candidates = &col;
  const NearestNode c = nearest_node(g.mesh, Vec3(0.0, 2.2, 0.0), opt);
  EXPECT_EQ(c.node, g.index_of[3][2]);
  EXPECT_NEAR(c.distance, std::sqrt(9.0 + 0.04), 1e-14);
}

TEST(Select, NearestNodeBeyondMaximumDistanceIsAnError) {
  const Grid g = make_grid();
  NearestOptions opt;
  opt.max_distance = 0.2;
  EXPECT_NO_THROW(nearest_node(g.mesh, Vec3(1.1, 1.1, 0.1), opt));  // 0.173 m
  try {
    SelectContext context;
    context.where = {"case.yaml", 12, 5};
    context.key = "absorbers[0].point";
    nearest_node(g.mesh, Vec3(1.1, 1.1, 0.2), opt, context);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("case.yaml:12:5: absorbers[0].point"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.244949"), std::string::npos) << msg;  // √(0.01+0.01+0.04)
  }
  const std::vector<Index> none;
  opt.candidates = &none;
  EXPECT_THROW(nearest_node(g.mesh, Vec3::Zero(), opt), InputError);
}

TEST(Select, UnionAndIntersectionAreSortedAndUnique) {
  EXPECT_EQ(set_union({5, 1, 3}, {3, 2, 2}), (std::vector<Index>{1, 2, 3, 5}));
  EXPECT_EQ(set_intersection({5, 1, 3, 3}, {3, 7, 5}), (std::vector<Index>{3, 5}));
  EXPECT_EQ(set_intersection({1}, {}), std::vector<Index>{});
}

TEST(Select, BadArgumentsAreInputErrors) {
  const Grid g = make_grid();
  EXPECT_THROW(nodes_in_box(g.mesh, Vec3::Zero(), Vec3::Ones(), -1e-3), InputError);
  EXPECT_THROW(nodes_in_box(g.mesh, Vec3(1, 0, 0), Vec3(0, 1, 1), 0.0), InputError);
  EXPECT_THROW(nodes_on_plane(g.mesh, Vec3::Zero(), Vec3::Zero(), 0.1), InputError);
  const std::vector<Index> bad = {0, 12};
  EXPECT_THROW(nodes_in_box(g.mesh, Vec3::Zero(), Vec3::Ones(), 0.0, &bad), InputError);
  NearestOptions opt;
  opt.max_distance = -1.0;
  EXPECT_THROW(nearest_node(g.mesh, Vec3::Zero(), opt), InputError);
}

}  // namespace
}  // namespace tmdfe::mesh
