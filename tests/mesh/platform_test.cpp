// Parametric cantilevered platform: grid counts by hand, requested coordinates on grid
// lines, orientation and total area of the deck, beam and brace lines, rejected parameters.
#include "mesh/platform.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh/select.h"

namespace tmdfe::mesh {
namespace {

PlatformParams plain() {
  PlatformParams p;
  p.length = 4.0;
  p.width = 2.0;
  p.thickness = 0.01;
  p.element_size = 0.5;
  return p;
}

/// A platform with everything: edge beams, a stiffener, cross beams, a brace, points.
PlatformParams full() {
  PlatformParams p = plain();
  p.edge_beam_depth = 0.2;
  p.stiffeners = {{"keel", 0.1, 0.15, 0.0}};
  p.cross_beams = {{"cross_mid", 1.3, 0.12, 0.0}, {"cross_tip", 4.0, 0.1, 0.03}};
  p.points = {{"pump", 2.2, 0.35}, {"tmd_tip", 4.0, 1.0}};
  p.braces = {{"knee", Vec3(0.0, 0.1, -1.5), 1.3, 0.1, 5}};
  return p;
}

double signed_area_z(const Mesh& m, const std::array<Index, 9>& e) {
  const int n = e[3] < 0 ? 3 : 4;
  double a = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3& p = m.x(e[k]);
    const Vec3& q = m.x(e[(k + 1) % n]);
    a += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  return a;
}

const BeamMember& member(const Platform& pf, const std::string& name) {
  for (const auto& b : pf.beams) {
    if (b.name == name) return b;
  }
  throw std::runtime_error("no member " + name);
}

void expect_input_error(const PlatformParams& p, const std::string& key) {
  try {
    make_platform(p);
    ADD_FAILURE() << "no error; expected one for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(key + ": ", 0), 0u) << e.what();  // no location
  }
}

TEST(Platform, PlainDeckCountsAndSets) {
  const Platform pf = make_platform(plain());
  // 4 m / 0.5 m = 8 intervals → 9 x lines; 2 m / 0.5 m = 4 → 5 y lines.
  EXPECT_EQ(pf.x_lines.size(), 9u);
  EXPECT_EQ(pf.y_lines.size(), 5u);
  EXPECT_EQ(pf.mesh.n_nodes(), 45);
  EXPECT_EQ(pf.deck.size(), 32u);
  EXPECT_EQ(pf.mesh.find_set("deck")->size(), 45u);
  ASSERT_EQ(pf.mesh.find_set("root")->size(), 5u);
  for (Index n : *pf.mesh.find_set("root")) EXPECT_EQ(pf.mesh.x(n).x(), 0.0);
  EXPECT_TRUE(pf.beams.empty());
  EXPECT_EQ(pf.mesh.find_set("brace_feet"), nullptr);
  EXPECT_EQ(pf.mesh.x(pf.deck_node(8, 4)), Vec3(4.0, 1.0, 0.0));
}

TEST(Platform, GridLinesPassThroughRequestedCoordinates) {
  const Platform pf = make_platform(full());
  // x forced {0, 1.3, 2.2, 4}: intervals 1.3, 0.9, 1.8 → 3 + 2 + 4 = 9 → 10 lines.
  // y forced {−1, 0.1, 0.35, 1}: intervals 1.1, 0.25, 0.65 → 3 + 1 + 2 = 6 → 7 lines.
  EXPECT_EQ(pf.x_lines.size(), 10u);
  EXPECT_EQ(pf.y_lines.size(), 7u);
  EXPECT_EQ(pf.mesh.n_nodes(), 70 + 5);  // + 5 brace nodes below the deck
  for (const auto& [name, where] : std::vector<std::pair<std::string, Vec3>>{
           {"pump", {2.2, 0.35, 0}}, {"tmd_tip", {4.0, 1.0, 0}}}) {
    const auto* set = pf.mesh.find_set(name);
    ASSERT_NE(set, nullptr);
    ASSERT_EQ(set->size(), 1u);
    EXPECT_EQ(pf.mesh.x(set->front()), where);  // exact: the lines are the given values
    const NearestNode nn = nearest_node(pf.mesh, where);
    EXPECT_EQ(nn.node, set->front());
    EXPECT_EQ(nn.distance, 0.0);
  }
}

TEST(Platform, CoordinatesWithinTheMergeToleranceShareALine) {
  PlatformParams p = plain();
  // 1e-9 × max(4, 2) = 4e-9 m merge tolerance: these collapse onto x = 4, x = 1 and y = 1;
  // the deck keeps its exact extent.
  p.points = {{"near_tip", 4.0 - 1e-9, 0.0}, {"a", 1.0, 1.0 + 1e-9}, {"b", 1.0 + 2e-9, 0.0}};
  const Platform pf = make_platform(p);
  EXPECT_EQ(pf.x_lines.size(), 9u);
  EXPECT_EQ(pf.y_lines.size(), 5u);
  EXPECT_EQ(pf.x_lines.back(), 4.0);
  EXPECT_EQ(pf.y_lines.back(), 1.0);
  EXPECT_EQ(pf.mesh.x(pf.mesh.find_set("near_tip")->front()), Vec3(4.0, 0.0, 0.0));
  EXPECT_EQ(pf.mesh.x(pf.mesh.find_set("b")->front()), Vec3(1.0, 0.0, 0.0));
  // 1e-8 apart: two lines.
  p.points = {{"c", 1.0 + 1e-8, 0.0}};
  EXPECT_EQ(make_platform(p).x_lines.size(), 10u);
}

TEST(Platform, ElementSidesRespectTheTargetSize) {
  for (const double h : {0.5, 0.37, 0.11}) {
    PlatformParams p = full();
    p.element_size = h;
    const Platform pf = make_platform(p);
    for (std::size_t k = 1; k < pf.x_lines.size(); ++k) {
      EXPECT_LE(pf.x_lines[k] - pf.x_lines[k - 1], h * (1 + 1e-12));
      EXPECT_GT(pf.x_lines[k] - pf.x_lines[k - 1], 0.0);
    }
    for (std::size_t k = 1; k < pf.y_lines.size(); ++k) {
      EXPECT_LE(pf.y_lines[k] - pf.y_lines[k - 1], h * (1 + 1e-12));
    }
  }
}

TEST(Platform, NxNyWithoutForcedLinesIsExact) {
  PlatformParams p = plain();
  p.element_size = 0;
  p.nx = 7;
  p.ny = 3;
  const Platform pf = make_platform(p);
  EXPECT_EQ(pf.x_lines.size(), 8u);
  EXPECT_EQ(pf.y_lines.size(), 4u);
  EXPECT_NEAR(pf.x_lines[1], 4.0 / 7.0, 1e-15);
}

TEST(Platform, DeckFacesPlusZAndCoversTheRectangle) {
  for (bool tri : {false, true}) {
    PlatformParams p = full();
    p.triangles = tri;
    const Platform pf = make_platform(p);
    EXPECT_EQ(pf.deck.size(), (tri ? 2u : 1u) * 9u * 6u);
    double area = 0;
    for (const auto& e : pf.deck) {
      EXPECT_EQ(e[3] < 0, tri);
      const double a = signed_area_z(pf.mesh, e);
      EXPECT_GT(a, 0.0);
      area += a;
    }
    EXPECT_NEAR(area, 4.0 * 2.0, 1e-12);
  }
}

TEST(Platform, BeamLinesAreContinuousWithEccentricOffsets) {
  const Platform pf = make_platform(full());
  ASSERT_EQ(pf.beams.size(), 5u);  // two edge beams, keel, two cross beams
  const double t = 0.01;
  const std::vector<std::tuple<std::string, bool, double, double>> expected = {
      // name, along x, position, centroid offset −(t/2 + centroid below top)
      {"edge_beam_neg_y", true, -1.0, -(t / 2 + 0.1)},
      {"edge_beam_pos_y", true, 1.0, -(t / 2 + 0.1)},
      {"keel", true, 0.1, -(t / 2 + 0.075)},
      {"cross_mid", false, 1.3, -(t / 2 + 0.06)},
      {"cross_tip", false, 4.0, -(t / 2 + 0.03)}};
  for (const auto& [name, along_x, pos, dz] : expected) {
    const BeamMember& b = member(pf, name);
    EXPECT_EQ(b.up, Vec3::UnitZ());
    EXPECT_NEAR(b.offset.z(), dz, 1e-15) << name;
    EXPECT_EQ(b.offset.head<2>(), Eigen::Vector2d::Zero());
    double length = 0;
    for (std::size_t k = 0; k < b.elements.size(); ++k) {
      if (k > 0) {
        EXPECT_EQ(b.elements[k][0], b.elements[k - 1][1]) << name;
      }
      const Vec3 a = pf.mesh.x(b.elements[k][0]), c = pf.mesh.x(b.elements[k][1]);
      EXPECT_EQ(along_x ? a.y() : a.x(), pos) << name;
      EXPECT_GT(along_x ? c.x() - a.x() : c.y() - a.y(), 0.0);
      length += (c - a).norm();
    }
    EXPECT_NEAR(length, along_x ? 4.0 : 2.0, 1e-12) << name;
    EXPECT_EQ(pf.mesh.find_set(name)->size(), b.elements.size() + 1);
  }
  EXPECT_EQ(pf.shell_offset, 0.0);
}

TEST(Platform, UndersideNodePlaneMovesTheOffsetsToTheShell) {
  PlatformParams p = full();
  p.node_plane = DeckNodePlane::underside;
  const Platform pf = make_platform(p);
  EXPECT_EQ(pf.shell_offset, 0.005);
  EXPECT_NEAR(member(pf, "keel").offset.z(), -0.075, 1e-15);
  EXPECT_NEAR(member(pf, "cross_tip").offset.z(), -0.03, 1e-15);
}

TEST(Platform, BraceRunsFromTheWallToTheBeamCentroid) {
  const Platform pf = make_platform(full());
  ASSERT_EQ(pf.braces.size(), 1u);
  const BraceMember& b = pf.braces[0];
  // Top end at (1.3, 0.1): on the keel (checked before cross beams): its centroid offset.
  EXPECT_NEAR(b.top_offset.z(), -(0.005 + 0.075), 1e-15);
  EXPECT_EQ(pf.mesh.x(b.wall_node), Vec3(0.0, 0.1, -1.5));
  EXPECT_EQ(pf.mesh.x(b.deck_node), Vec3(1.3, 0.1, 0.0));
  ASSERT_EQ(b.elements.size(), 5u);
  EXPECT_EQ(b.elements.front()[0], b.wall_node);
  EXPECT_EQ(b.elements.back()[1], b.deck_node);
  const Vec3 start(0.0, 0.1, -1.5), top = Vec3(1.3, 0.1, 0.0) + b.top_offset;
  for (std::size_t k = 0; k < b.elements.size(); ++k) {
    if (k > 0) {
      EXPECT_EQ(b.elements[k][0], b.elements[k - 1][1]);
    }
    // The element's first node (wall node, then the intermediate ones) on the brace line.
    const Vec3 p = pf.mesh.x(b.elements[k][0]);
    EXPECT_NEAR((p - start).cross(top - start).norm(), 0.0, 1e-12);          // on the line
    EXPECT_NEAR((p - start).norm(), (top - start).norm() * k / 5.0, 1e-12);  // evenly spaced
  }
  EXPECT_EQ(*pf.mesh.find_set("brace_feet"), std::vector<Index>{b.wall_node});
  EXPECT_EQ(pf.mesh.find_set("knee")->size(), 6u);
}

TEST(Platform, RootPointsClampOnlyThoseNodes) {
  PlatformParams p = plain();
  p.root_points = {-0.8, 0.8, 0.8};
  const Platform pf = make_platform(p);
  const auto& root = *pf.mesh.find_set("root");
  ASSERT_EQ(root.size(), 2u);
  EXPECT_EQ(pf.mesh.x(root[0]), Vec3(0.0, -0.8, 0.0));
  EXPECT_EQ(pf.mesh.x(root[1]), Vec3(0.0, 0.8, 0.0));
}

TEST(Platform, ErrorCarriesTheCallersLocation) {
  PlatformParams p = plain();
  p.where = {"deck.yaml", 7, 3};
  p.key = "structure.platform";
  p.width = -1;
  try {
    make_platform(p);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "deck.yaml:7:3: structure.platform.width: -1; expected a finite value > 0 (m)");
  }
}

TEST(Platform, InvalidParametersNameTheirKey) {
  PlatformParams p = plain();
  p.length = 0;
  expect_input_error(p, "platform.length");
  p = plain();
  p.thickness = -0.01;
  expect_input_error(p, "platform.thickness");
  p = plain();
  p.nx = 4;
  expect_input_error(p, "platform.nx");
  p = plain();
  p.element_size = 0;
  p.nx = 4;
  expect_input_error(p, "platform.ny");
  p = full();
  p.cross_beams[1].position = 4.1;
  expect_input_error(p, "platform.cross_beams[1].position");
  p = full();
  p.stiffeners[0].depth = 0;
  expect_input_error(p, "platform.stiffeners[0].depth");
  p = full();
  p.cross_beams[0].centroid_from_top = 0.5;
  expect_input_error(p, "platform.cross_beams[0].centroid_from_top");
  p = full();
  p.points[1].name = "pump";
  expect_input_error(p, "platform.points[1].name");
  p = full();
  p.points[0].name = "root";
  expect_input_error(p, "platform.points[0].name");
  p = full();
  p.points[0].y = -1.5;
  expect_input_error(p, "platform.points[0].y");
  p = full();
  p.braces[0].x = 2.0;  // (2, 0.5): no beam along y = 0.5, none across x = 2
  p.braces[0].y = 0.5;
  expect_input_error(p, "platform.braces[0]");
  p = full();
  p.braces[0].wall_point.x() = 0.2;
  expect_input_error(p, "platform.braces[0].wall_point.x");
  p = full();
  p.braces[0].wall_point.z() = 0.0;
  expect_input_error(p, "platform.braces[0].wall_point.z");
  p = full();
  p.braces[0].divisions = 0;
  expect_input_error(p, "platform.braces[0].divisions");
  p = plain();
  p.root_points = {1.2};
  expect_input_error(p, "platform.root_points[0]");
}

// element: mitc9 — 9-node cells on the corner lines, the mid-lines in between; every cell
// is a convex 9-node quad (Gmsh order) with its mid-side nodes at the side midpoints; the
// deck beams run through the corner and mid-side nodes (two beam elements per cell side).
TEST(Platform, QuadraticDeckHasNineNodeCellsAndBeamsThroughMidSideNodes) {
  PlatformParams p = full();
  const Platform lin = make_platform(p);
  p.quadratic = true;
  const Platform pf = make_platform(p);
  EXPECT_EQ(pf.x_lines.size(), 2 * lin.x_lines.size() - 1);
  EXPECT_EQ(pf.y_lines.size(), 2 * lin.y_lines.size() - 1);
  ASSERT_EQ(pf.deck.size(), lin.deck.size());
  double area = 0;
  for (const auto& e : pf.deck) {
    for (int k = 0; k < 9; ++k) ASSERT_GE(e[k], 0);
    for (int k = 0; k < 4; ++k) {
      const Vec3 mid = 0.5 * (pf.mesh.x(e[k]) + pf.mesh.x(e[(k + 1) % 4]));
      EXPECT_LT((pf.mesh.x(e[4 + k]) - mid).norm(), 1e-12);
    }
    const double a = signed_area_z(pf.mesh, e);  // corners only
    EXPECT_GT(a, 0.0);
    area += a;
  }
  EXPECT_NEAR(area, p.length * p.width, 1e-12);
  // Same members, twice the elements, every deck node of the line used.
  ASSERT_EQ(pf.beams.size(), lin.beams.size());
  for (std::size_t b = 0; b < pf.beams.size(); ++b) {
    EXPECT_EQ(pf.beams[b].elements.size(), 2 * lin.beams[b].elements.size()) << pf.beams[b].name;
  }
  // Requested points and brace tops stay on cell corners (even lines).
  for (const auto& br : pf.braces) {
    const Vec3 top = pf.mesh.x(br.deck_node);
    const auto ix = std::find(pf.x_lines.begin(), pf.x_lines.end(), top.x()) - pf.x_lines.begin();
    EXPECT_EQ(ix % 2, 0);
  }
  EXPECT_EQ(pf.mesh.find_set("root")->size(), pf.y_lines.size());
  p.triangles = true;
  expect_input_error(p, "platform.element");
}

}  // namespace
}  // namespace tmdfe::mesh
