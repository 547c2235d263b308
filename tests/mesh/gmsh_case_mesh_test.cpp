// The shipped Gmsh mesh cases/meshes/platform.msh (from platform.geo): groups, counts,
// geometry against the .geo's closed-form values.
#include <gtest/gtest.h>

#include <string>

#include "mesh/gmsh_reader.h"
#include "mesh/select.h"

namespace tmdfe::mesh {
namespace {

GmshMesh platform_mesh() {
  return read_gmsh(std::string(TMDFE_SOURCE_DIR) + "/cases/meshes/platform.msh");
}

TEST(GmshCaseMesh, PlatformHasItsGroupsAndOnlyQuads) {
  const GmshMesh g = platform_mesh();
  // Counts as meshed by Gmsh 4.8.4; another Gmsh version may mesh differently: update them.
  EXPECT_EQ(g.mesh.n_nodes(), 444);
  EXPECT_TRUE(g.warnings.empty());
  std::vector<std::string> names;
  for (const auto& pg : g.physical_groups) names.push_back(pg.name);
  EXPECT_EQ(names.size(), 9u);
  const auto& deck = g.element_groups.at("deck");
  EXPECT_EQ(deck.size(), 400u);
  for (Index e : deck) EXPECT_EQ(g.elements[e].type, GmshElementType::quad);
  EXPECT_EQ(g.mesh.find_set("deck")->size(), 444u);  // every node is on the deck
  // Root edge: 3 m long, all its lines on x = 0, total length 3.
  double root_length = 0;
  for (Index e : g.element_groups.at("root")) {
    const auto& n = g.elements[e].nodes;
    EXPECT_EQ(g.mesh.x(n[0]).x(), 0.0);
    EXPECT_EQ(g.mesh.x(n[1]).x(), 0.0);
    root_length += (g.mesh.x(n[1]) - g.mesh.x(n[0])).norm();
  }
  EXPECT_NEAR(root_length, 3.0, 1e-12);
  const auto& root = *g.mesh.find_set("root");
  EXPECT_EQ(root.size(), g.element_groups.at("root").size() + 1);  // an open chain
  // The root set is exactly the deck nodes on the plane x = 0.
  EXPECT_EQ(root, nodes_on_plane(g.mesh, Vec3::Zero(), Vec3::UnitX(), 1e-9));
}

TEST(GmshCaseMesh, DeckAreaIsOutlineMinusHatchAndFacesPlusZ) {
  const GmshMesh g = platform_mesh();
  double area = 0;
  for (Index e : g.element_groups.at("deck")) {
    const auto& n = g.elements[e].nodes;
    // Quad area ½ (d₁ × d₂)·ẑ with the diagonals: signed, + for counter-clockwise about +z.
    const double a =
        0.5 * (g.mesh.x(n[2]) - g.mesh.x(n[0])).cross(g.mesh.x(n[3]) - g.mesh.x(n[1])).z();
    EXPECT_GT(a, 0.0);
    area += a;
  }
  EXPECT_NEAR(area, 6.0 * 3.0 - 1.0 * 0.8, 1e-10);
}

TEST(GmshCaseMesh, NamedPointsAreNodesAtTheGeoCoordinates) {
  const GmshMesh g = platform_mesh();
  const std::vector<std::pair<std::string, Vec3>> points = {
      {"pump_mount_1", {1.2, -0.4, 0}}, {"pump_mount_2", {1.8, -0.4, 0}},
      {"pump_mount_3", {1.8, 0.4, 0}},  {"pump_mount_4", {1.2, 0.4, 0}},
      {"tmd_centre", {5.4, 0.0, 0}},    {"tmd_tip_pos_y", {6.0, 1.5, 0}},
      {"tmd_tip_neg_y", {6.0, -1.5, 0}}};
  for (const auto& [name, x] : points) {
    const auto node = g.mesh.find(name);
    ASSERT_TRUE(node.has_value()) << name;
    EXPECT_NEAR((g.mesh.x(*node) - x).norm(), 0.0, 1e-12) << name;
    EXPECT_EQ(*g.mesh.find_set(name), std::vector<Index>{*node});
    EXPECT_EQ(nearest_node(g.mesh, x).node, *node);
  }
}

}  // namespace
}  // namespace tmdfe::mesh
