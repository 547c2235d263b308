// Structured generators: node counts and positions, counter-clockwise cells (normal as
// documented), cell areas summing to the exact surface area, deterministic distortion that
// leaves the boundary alone, cylindrical panel on its radius, beam lines reusing end nodes.
#include "mesh/structured.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tmdfe::mesh {
namespace {

Vec3 quad_normal_area(const Mesh& m, const std::array<Index, 4>& q) {
  // ½ (x3 − x1) × (x4 − x2): normal times area for a planar quad.
  return 0.5 * (m.x(q[2]) - m.x(q[0])).cross(m.x(q[3]) - m.x(q[1]));
}

Vec3 tri_normal_area(const Mesh& m, const std::array<Index, 3>& t) {
  return 0.5 * (m.x(t[1]) - m.x(t[0])).cross(m.x(t[2]) - m.x(t[0]));
}

TEST(RectangularPlate, GridNodesCellsAndAreaAreExact) {
  Mesh m;
  m.add_node(Vec3(9, 9, 9));  // an existing node: indices must not assume an empty mesh
  const Vec3 o(1, 2, 3), a(2, 0, 0), b(0, 0, 1.5);  // plate in the x–z plane, normal −y
  const auto g = rectangular_plate(m, o, a, b, 4, 3);
  EXPECT_EQ(g.nodes.size(), 20u);
  EXPECT_EQ(g.quads.size(), 12u);
  EXPECT_TRUE(g.triangles.empty());
  EXPECT_EQ(g.node(0, 0), 1);
  EXPECT_LT((m.x(g.node(4, 3)) - (o + a + b)).norm(), 1e-15);
  EXPECT_LT((m.x(g.node(1, 2)) - (o + a / 4 + 2 * b / 3)).norm(), 1e-15);
  const Vec3 n = a.cross(b).normalized();
  double area = 0;
  for (const auto& q : g.quads) {
    const Vec3 na = quad_normal_area(m, q);
    EXPECT_GT(na.dot(n), 0.0);  // counter-clockwise about a × b
    area += na.norm();
  }
  EXPECT_NEAR(area, 3.0, 1e-14);
}

TEST(RectangularPlate, TrianglesSplitEveryCellCounterClockwise) {
  Mesh m;
  PlateOptions o;
  o.triangles = true;
  const auto g = rectangular_plate(m, Vec3::Zero(), Vec3(3, 0, 0), Vec3(0, 2, 0), 3, 2, o);
  EXPECT_EQ(g.triangles.size(), 12u);
  EXPECT_TRUE(g.quads.empty());
  double area = 0;
  for (const auto& t : g.triangles) {
    const Vec3 na = tri_normal_area(m, t);
    EXPECT_GT(na.z(), 0.0);
    area += na.norm();
  }
  EXPECT_NEAR(area, 6.0, 1e-14);
}

TEST(RectangularPlate, DistortionIsSeededInteriorOnlyAndAreaPreserving) {
  PlateOptions o;
  o.distortion = 0.3;
  o.seed = 5;
  Mesh m1, m2, m3, reg;
  const auto g1 = rectangular_plate(m1, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 1, 0), 6, 6, o);
  rectangular_plate(m2, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 1, 0), 6, 6, o);
  o.seed = 6;
  rectangular_plate(m3, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 1, 0), 6, 6, o);
  const auto gr = rectangular_plate(reg, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 1, 0), 6, 6);
  double moved = 0, differs = 0, area = 0;
  for (int j = 0; j <= 6; ++j) {
    for (int i = 0; i <= 6; ++i) {
      const Index k = g1.node(i, j);
      EXPECT_EQ(m1.x(k), m2.x(k));  // same seed, same mesh
      const double d = (m1.x(k) - reg.x(gr.node(i, j))).norm();
      const bool boundary = i == 0 || j == 0 || i == 6 || j == 6;
      if (boundary) EXPECT_EQ(d, 0.0);
      EXPECT_LE(d, 0.3 * std::sqrt(2.0) / 6 + 1e-15);
      moved = std::max(moved, d);
      differs = std::max(differs, (m1.x(k) - m3.x(k)).norm());
    }
  }
  for (const auto& q : g1.quads) {
    const Vec3 na = quad_normal_area(m1, q);
    EXPECT_GT(na.z(), 0.0);  // still convex enough to keep the orientation
    area += na.z();
  }
  EXPECT_GT(moved, 0.02);
  EXPECT_GT(differs, 0.02);
  EXPECT_NEAR(area, 1.0, 1e-14);
}

TEST(CylindricalPanel, NodesOnRadiusNormalOutwardAreaExactInTheLimit) {
  Mesh m;
  const double R = 25, L = 50, phi = 40 * std::numbers::pi / 180;
  const auto g = cylindrical_panel(m, R, -25, L, -phi, phi, 8, 16);
  EXPECT_EQ(g.nodes.size(), 9u * 17u);
  for (Index k : g.nodes) EXPECT_NEAR(std::hypot(m.x(k).y(), m.x(k).z()), R, 1e-12);
  EXPECT_NEAR(m.x(g.node(0, 0)).x(), -25, 1e-14);
  EXPECT_NEAR(m.x(g.node(8, 16)).x(), 25, 1e-14);
  EXPECT_NEAR(std::atan2(m.x(g.node(0, 16)).y(), m.x(g.node(0, 16)).z()), phi, 1e-14);
  double area = 0;
  for (const auto& q : g.quads) {
    const Vec3 na = quad_normal_area(m, q);
    Vec3 c = Vec3::Zero();
    for (Index k : q) c += m.x(k) / 4;
    EXPECT_GT(na.dot(Vec3(0, c.y(), c.z())), 0.0);  // outward
    area += na.norm();
  }
  // Chord polygon: area = L · 2·16·R·sin(φ/16) exactly (flat facets on the chords).
  EXPECT_NEAR(area, L * 2 * 16 * R * std::sin(phi / 16), 1e-9);
}

TEST(BeamLine, EvenlySpacedAndReusesEndNodes) {
  Mesh m;
  const Index a = m.add_node(Vec3(0, 0, 0));
  const Index b = m.add_node(Vec3(0, 0, 3));
  const auto l = beam_line(m, m.x(a), m.x(b), 6, a, b);
  ASSERT_EQ(l.nodes.size(), 7u);
  EXPECT_EQ(l.nodes.front(), a);
  EXPECT_EQ(l.nodes.back(), b);
  EXPECT_EQ(m.n_nodes(), 2 + 5);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(l.segments[i][0], l.nodes[i]);
    EXPECT_EQ(l.segments[i][1], l.nodes[i + 1]);
    EXPECT_NEAR((m.x(l.nodes[i + 1]) - m.x(l.nodes[i])).norm(), 0.5, 1e-15);
  }
  const auto fresh = beam_line(m, Vec3(1, 0, 0), Vec3(2, 0, 0), 2);
  EXPECT_EQ(m.n_nodes(), 7 + 3);
  EXPECT_EQ(fresh.nodes.front(), 7);
}

}  // namespace
}  // namespace tmdfe::mesh
