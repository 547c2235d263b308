// Shells in case files: shell_sections, platforms, meshes, geometric node sets, nearest-node
// aliases and pressure loads — values in SI, the model build_model makes from them, and
// every error path with its file:line:col, key, value and rule.
#include <cmath>
#include <fstream>
#include <set>

#include "fem/assembly.h"
#include "mesh/platform.h"
#include "read_case_fixture.h"
#include "study/build/build_model.h"
#include "study/analyses/run_harmonic.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;

// Lines 1-3 of every shell case.
const std::string kShellBase =
    "materials: {steel: {E: 210e9, nu: 0.3, rho: 7850, loss_factor: 0.01}}\n"
    "sections: {rhs: {shape: rect_hollow, b: 0.05, h: 0.1, t: 0.004}, "
    "gen: {shape: general, A: 1e-3, Iy: 1e-6, Iz: 1e-6, J: 1e-6}}\n"
    "shell_sections: {plate: {thickness: 0.008, material: steel, rayleigh: {beta: 1e-5}}}\n";
const std::string kModal = "analyses: [{type: modal, modes: 4}]\n";

// A 2 m x 1 m deck (line 4 onwards), edge beams and a stiffener, root clamped.
const std::string kPlatform =
    "platforms:\n"                                                         // 4
    "  deck:\n"                                                            // 5
    "    length: 2\n"                                                      // 6
    "    width: 1\n"                                                       // 7
    "    origin: [1, 2, 3]\n"                                              // 8
    "    shell: plate\n"                                                   // 9
    "    divisions: [8, 4]\n"                                              // 10
    "    node_plane: underside\n"                                          // 11
    "    edge_beams: {section: rhs, material: steel}\n"                    // 12
    "    stiffeners: [{name: s0, y: 0, section: rhs, material: steel}]\n"  // 13
    "    points: {m1: [1, 0.25], tip: [2, 0]}\n";                          // 14

mesh::PlatformParams code_params() {
  mesh::PlatformParams p;
  p.length = 2, p.width = 1, p.thickness = 0.008, p.nx = 8, p.ny = 4;
  p.edge_beam_depth = 0.1;
  p.stiffeners = {{"s0", 0.0, 0.1, 0.0}};
  p.points = {{"m1", 1, 0.25}, {"tip", 2, 0}};
  p.node_plane = mesh::DeckNodePlane::underside;
  return p;
}

TEST_F(ReadCase, ShellSectionAndPlatformValuesArriveInSI) {
  const Case c = read_case(write(kShellBase + kPlatform + kModal));
  const ShellSectionDef& s = c.shell_sections.at("plate");
  EXPECT_EQ(s.thickness, 0.008);
  EXPECT_EQ(s.material, "steel");
  ASSERT_TRUE(s.rayleigh);
  EXPECT_EQ(s.rayleigh->beta, 1e-5);
  ASSERT_EQ(c.platforms.size(), 1u);
  const PlatformDef& d = c.platforms[0].second;
  EXPECT_EQ(d.origin, Vec3(1, 2, 3));
  EXPECT_EQ(d.params.thickness, 0.008);  // from the shell section
  EXPECT_EQ(d.params.nx, 8);
  EXPECT_EQ(d.params.edge_beam_depth, 0.1);  // h of the rect_hollow section
  ASSERT_EQ(d.params.stiffeners.size(), 1u);
  EXPECT_EQ(d.params.stiffeners[0].depth, 0.1);
  EXPECT_EQ(d.beam_sections.at("edge_beam_pos_y").first, "rhs");
  EXPECT_EQ(d.params.node_plane, mesh::DeckNodePlane::underside);
  ASSERT_TRUE(mesh_case(c).platforms.at("deck"));
}

TEST_F(ReadCase, PlatformFromTheCaseEqualsThePlatformBuiltInCode) {
  const BuiltModel m = build_model(read_case(write(kShellBase + kPlatform + kModal)));
  const mesh::Platform p = mesh::make_platform(code_params());
  const Vec3 origin(1, 2, 3);
  ASSERT_EQ(m.model.mesh.n_nodes(), p.mesh.n_nodes());
  for (Index i = 0; i < p.mesh.n_nodes(); ++i) {
    EXPECT_EQ(m.model.mesh.x(i), origin + p.mesh.x(i));
  }
  ASSERT_EQ(m.model.shells.size(), p.deck.size());
  for (std::size_t e = 0; e < p.deck.size(); ++e) {
    EXPECT_EQ(m.model.shells[e].nodes, p.deck[e]);
    EXPECT_EQ(m.model.shells[e].offset, 0.004);  // underside nodes: + t/2
    EXPECT_EQ(m.model.shells[e].thickness, 0.008);
    EXPECT_EQ(m.model.shells[e].loss_factor, 0.01);
    EXPECT_EQ(m.model.shells[e].rayleigh_beta, 1e-5);
  }
  std::size_t n_beams = 0;
  for (const auto& b : p.beams) {
    for (const auto& el : b.elements) {
      ASSERT_LT(n_beams, m.model.beams.size());
      const fem::Beam& fb = m.model.beams[n_beams++];
      EXPECT_EQ(fb.n1, el[0]);
      EXPECT_EQ(fb.n2, el[1]);
      EXPECT_EQ(fb.offset1, b.offset);
      EXPECT_EQ(fb.offset2, b.offset);
      EXPECT_EQ(fb.offset1, Vec3(0, 0, -0.05));  // centroid half the depth below the tops
    }
  }
  EXPECT_EQ(n_beams, m.model.beams.size());
  // The root is clamped, all six DOFs of each root node.
  EXPECT_EQ(m.model.fixed.size(), 6 * p.mesh.find_set("root")->size());
  EXPECT_EQ(*m.model.mesh.find("deck.m1"), p.mesh.find_set("m1")->front());
  EXPECT_EQ(*m.model.mesh.find_set("deck.s0"), *p.mesh.find_set("s0"));
  // The same model built in code assembles to the same matrices.
  fem::Model code;
  for (Index i = 0; i < p.mesh.n_nodes(); ++i) code.mesh.add_node(origin + p.mesh.x(i));
  for (const auto& q : p.deck) {
    fem::Shell s;
    s.nodes = q;
    s.thickness = 0.008;
    s.material = {210e9, 0.3, 7850};
    s.offset = p.shell_offset;
    code.shells.push_back(s);
  }
  for (const auto& b : p.beams) {
    for (const auto& el : b.elements) {
      fem::Beam fb;
      fb.n1 = el[0], fb.n2 = el[1], fb.up = b.up;
      fb.material = {210e9, 0.3, 7850};
      fb.section = fem::rect_hollow_section(0.05, 0.1, 0.004, 0.3);
      fb.offset1 = fb.offset2 = b.offset;
      code.beams.push_back(fb);
    }
  }
  const fem::GlobalMatrices a = fem::assemble(m.model), b = fem::assemble(code);
  EXPECT_LT((a.K - b.K).norm(), 1e-12 * a.K.norm());
  EXPECT_LT((a.M - b.M).norm(), 1e-12 * a.M.norm());
}

TEST_F(ReadCase, PressureResultantIsPressureTimesArea) {
  // Mid-surface nodes, a deck of 2 m x 1 m; a box selecting the cells x in [0, 1]: half.
  std::string text = kShellBase + kPlatform + kModal +
                     "node_sets: {near_half: {box: {min: [1, 1.5, 2], max: [2, 2.5, 4]}}}\n"
                     "loads: {p: [{type: pressure, on: deck, pressure: 1500}],\n"
                     "        half: [{type: pressure, on: near_half, pressure: -800}]}\n";
  const Case c = read_case(write(text));
  EXPECT_EQ(c.loads.at("p")[0].kind, LoadDef::Kind::pressure);
  EXPECT_EQ(c.loads.at("p")[0].pressure, 1500);
  const BuiltModel m = build_model(c);
  const Matrix R = fem::rigid_body_modes(m.model.mesh, Vec3::Zero());
  const Vector f = resolve_loads(c, {"p"}, m).at(0.0).real();
  const Vector r = R.transpose() * f;
  EXPECT_NEAR(r(2) / (1500 * 2.0 * 1.0), 1.0, 1e-12);  // deck normals +z
  EXPECT_NEAR(std::hypot(r(0), r(1)), 0.0, 1e-9);
  // Moment about the global x axis of a uniform load centred at y = 2: F·y.
  EXPECT_NEAR(r(3) / (1500 * 2.0 * 2.0), 1.0, 1e-12);
  const Vector fh = resolve_loads(c, {"half"}, m).at(0.0).real();
  EXPECT_NEAR((R.transpose() * fh)(2) / (-800 * 1.0 * 1.0), 1.0, 1e-12);
}

TEST_F(ReadCase, HarmonicPressureIsAPhasor) {
  const std::string text =
      kShellBase + kPlatform + kModal +
      "loads: {p: [{type: pressure, on: deck, pressure: 100, phase_deg: 90}]}\n";
  const Case c = read_case(write(text));
  const BuiltModel m = build_model(c);
  const Eigen::VectorXcd f = resolve_loads(c, {"p"}, m).at(10.0);
  const Matrix R = fem::rigid_body_modes(m.model.mesh, Vec3::Zero());
  const Complex fz = (R.col(2).cast<Complex>().transpose() * f)(0);
  EXPECT_NEAR(fz.real(), 0.0, 1e-9);
  EXPECT_NEAR(fz.imag() / (100 * 2.0), 1.0, 1e-12);
}

TEST_F(ReadCase, NodeSelectionsAndNearestAliases) {
  const std::string text =
      kShellBase + kPlatform + kModal +
      "nodes: {P: {nearest: [2.24, 2.01, 3.1], max_distance: 0.2}}\n"
      "node_sets:\n"
      "  tip_edge: {plane: {point: [3, 0, 0], normal: [2, 0, 0]}}\n"
      "  corner: {box: {min: [0.9, 1.4, 2.9], max: [1.3, 1.8, 3.1], tolerance: 0.01}}\n";
  const Case c = read_case(write(text));
  const BuiltModel m = build_model(c);
  // Grid: x every 0.25 m, y every 0.25 m (8 x 4 divisions).
  const auto* tip = m.model.mesh.find_set("tip_edge");
  ASSERT_TRUE(tip);
  EXPECT_EQ(tip->size(), 5u);
  for (Index n : *tip) EXPECT_NEAR(m.model.mesh.x(n).x(), 3.0, 1e-12);
  // x in {1, 1.25} (1.3 + 0.01 < 1.5), y in {1.5, 1.75}: 4 nodes.
  EXPECT_EQ(m.model.mesh.find_set("corner")->size(), 4u);
  const Index p = *m.model.mesh.find("P");
  EXPECT_EQ(m.model.mesh.x(p), Vec3(2.25, 2.0, 3.0));
}

TEST_F(ReadCase, EmptySelectionIsAnErrorAtItsKey) {
  const std::string text = kShellBase + kPlatform + kModal +
                           "node_sets: {none: {box: {min: [10, 10, 10], max: [11, 11, 11]}}}\n";
  try {
    build_model(read_case(write(text)));
    ADD_FAILURE() << "an empty selection was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("case.yaml:16:19: node_sets.none: selects no node"));
  }
}

TEST_F(ReadCase, NearestBeyondMaxDistanceIsAnError) {
  const std::string text =
      kShellBase + kPlatform + kModal + "nodes: {far: {nearest: [9, 9, 9], max_distance: 0.1}}\n";
  try {
    build_model(read_case(write(text)));
    ADD_FAILURE() << "a far nearest node was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("case.yaml:16:9: nodes.far"));
  }
}

TEST_F(ReadCase, PlatformNamesAreUsableAsPointsAndSets) {
  const std::string text = kShellBase + kPlatform + kModal +
                           "point_masses: [{node: deck.tip, mass: 5}]\n"
                           "supports: [{nodes: [deck.s0], fix: [uz]}]\n";
  const Case c = read_case(write(text));
  EXPECT_EQ(c.point_masses[0].node.name, "deck.tip");
  const BuiltModel m = build_model(c);
  EXPECT_EQ(m.model.mesh.x(*m.model.mesh.find("deck.tip")), Vec3(3, 2, 3));
}

// ---- Gmsh meshes -----------------------------------------------------------------------

const std::string kMsh = std::string(TMDFE_SOURCE_DIR) + "/cases/meshes/platform.msh";

TEST_F(ReadCase, GmshMeshGroupsBecomeShellsSetsAndPoints) {
  const std::string text = kShellBase + "meshes: {g: {file: " + kMsh +
                           ", shells: [{group: deck, section: plate}]}}\n" + kModal +
                           "supports: [{nodes: [g.root], fix: all}]\n"
                           "point_masses: [{node: g.tmd_centre, mass: 1}]\n";
  const Case c = read_case(write(text));
  ASSERT_EQ(c.meshes.size(), 1u);
  EXPECT_EQ(mesh_case(c).meshes.at("g")->mesh.n_nodes(), 444);
  const BuiltModel m = build_model(c);
  EXPECT_EQ(m.model.shells.size(), 400u);
  EXPECT_EQ(m.model.mesh.x(*m.model.mesh.find("g.tmd_centre")), Vec3(5.4, 0, 0));
  std::size_t on_wall = 0;
  for (const Vec3& x : m.model.mesh.coordinates()) on_wall += x.x() == 0.0;
  EXPECT_EQ(m.model.mesh.find_set("g.root")->size(), on_wall);
  EXPECT_GT(on_wall, 2u);
  double area = 0;
  for (const auto& s : m.model.shells) {
    const auto& x = m.model.mesh;
    area += 0.5 * (x.x(s.nodes[2]) - x.x(s.nodes[0])).cross(x.x(s.nodes[3]) - x.x(s.nodes[1])).z();
  }
  EXPECT_NEAR(area, 17.2, 1e-10);
}

TEST_F(ReadCase, GmshFileIsRelativeToTheCaseFile) {
  std::ifstream in(kMsh);
  std::ofstream(dir_ / "copy.msh") << in.rdbuf();
  const Case c = read_case(write(kShellBase + "meshes: {g: {file: copy.msh, shells: " +
                                 "[{group: deck, section: plate}]}}\n" + kModal));
  EXPECT_EQ(c.meshes[0].second.file, (dir_ / "copy.msh").string());
}

TEST_F(ReadCase, PlatformRootFreeLeavesTheRootToTheCase) {
  std::string text = kShellBase + kPlatform + kModal;
  text.replace(text.find("    node_plane: underside\n"), 25,
               "    node_plane: underside\n    root: free\n");
  const Case c = read_case(write(text));
  EXPECT_FALSE(c.platforms[0].second.clamp_root);
  const BuiltModel m = build_model(c);
  EXPECT_TRUE(m.model.fixed.empty());  // nothing clamped: the root is the case's business
  EXPECT_NE(m.model.mesh.find_set("deck.root"), nullptr);
  std::string bad = kShellBase + kPlatform + kModal;
  bad.replace(bad.find("    node_plane: underside\n"), 25,
              "    node_plane: underside\n    root: loose\n");
  EXPECT_THAT(error_of(bad),
              HasSubstr("case.yaml:12:11: platforms.deck.root: 'loose'; expected edge, free, or {y: [y1, y2, ...]} (m)"));
}

TEST_F(ReadCase, PlatformRootPointsAndTriangles) {
  std::string text = kShellBase + kPlatform + kModal;
  text.replace(text.find("    node_plane: underside\n"), 25,
               "    node_plane: mid_surface\n    root: {y: [-0.5, 0.5]}\n    triangles: true\n");
  const Case c = read_case(write(text));
  EXPECT_EQ(c.platforms[0].second.params.root_points, (std::vector<double>{-0.5, 0.5}));
  const BuiltModel m = build_model(c);
  EXPECT_EQ(m.model.fixed.size(), 12u);  // two root points, six DOFs each
  EXPECT_EQ(m.model.shells.size(), 2u * 8 * 4);
  for (const auto& s : m.model.shells) {
    EXPECT_TRUE(s.is_triangle());
    EXPECT_EQ(s.offset, 0.0);  // mid-surface nodes
  }
  // Beams hang half a deck thickness plus half their depth below mid-surface nodes.
  EXPECT_EQ(m.model.beams.front().offset1, Vec3(0, 0, -(0.004 + 0.05)));
}

TEST_F(ReadCase, PlatformElementMitc9GivesNineNodeShellsAndBeamsThroughMidSideNodes) {
  std::string text = kShellBase + kPlatform + kModal;
  text.replace(text.find("    node_plane: underside\n"), 25,
               "    node_plane: underside\n    element: mitc9\n");
  const Case c = read_case(write(text));
  EXPECT_TRUE(c.platforms[0].second.params.quadratic);
  const BuiltModel m = build_model(c);
  EXPECT_EQ(m.model.shells.size(), 8u * 4);
  for (const auto& s : m.model.shells) EXPECT_EQ(s.n_nodes(), 9);
  // Every beam node is a deck node of some shell (corner or mid-side).
  std::set<Index> shell_nodes;
  for (const auto& s : m.model.shells) {
    for (int k = 0; k < 9; ++k) shell_nodes.insert(s.nodes[k]);
  }
  for (const auto& b : m.model.beams) {
    if (b.offset1 != b.offset2) continue;  // brace elements run off the deck
    EXPECT_TRUE(shell_nodes.count(b.n1) && shell_nodes.count(b.n2));
  }
  for (const char* bad : {"mitc8", "triangles"}) {
    std::string t = kShellBase + kPlatform + kModal;
    const std::string value = std::string(bad) == "triangles" ? "mitc9\n    triangles: true"
                                                              : std::string(bad);
    t.replace(t.find("    node_plane: underside\n"), 25,
              "    node_plane: underside\n    element: " + value + "\n");
    EXPECT_THAT(error_of(t), HasSubstr("platforms.deck.element"));
  }
}

TEST_F(ReadCase, GmshMemberGroupBecomesOffsetBeams) {
  const std::string text = kShellBase + "meshes: {g: {file: " + kMsh +
                           ", members: [{group: root, section: rhs, material: steel, "
                           "up: [0, 0, 2], offset: [0, 0, -0.05]}]}}\n" +
                           kModal;
  const Case c = read_case(write(text));
  const MeshDef::Members& md = c.meshes[0].second.members.at(0);
  EXPECT_EQ(md.up, Vec3(0, 0, 1));
  EXPECT_EQ(md.offset, Vec3(0, 0, -0.05));
  const BuiltModel m = build_model(c);
  EXPECT_EQ(m.model.beams.size(), m.meshes.meshes.at("g")->element_groups.at("root").size());
  EXPECT_TRUE(m.model.shells.empty());
  double length = 0;
  for (const auto& b : m.model.beams) {
    EXPECT_EQ(b.offset1, Vec3(0, 0, -0.05));
    EXPECT_EQ(b.offset2, Vec3(0, 0, -0.05));
    length += (m.model.mesh.x(b.n2) - m.model.mesh.x(b.n1)).norm();
  }
  EXPECT_NEAR(length, 3.0, 1e-12);  // the root edge of platform.geo
}

TEST_F(ReadCase, GmshMemberUpParallelToALineIsRejected) {
  const std::string msg = error_of(kShellBase + "meshes: {g: {file: " + kMsh +
                                   ", members: [{group: root, section: rhs, material: steel, "
                                   "up: [0, 1, 0]}]}}\n" +
                                   kModal);
  EXPECT_THAT(msg, HasSubstr("meshes.g.members[0].up: [0, 1, 0] is parallel to element"));
  EXPECT_THAT(msg, HasSubstr("expected an up direction not parallel to any of its lines"));
}

// ---- errors ----------------------------------------------------------------------------

TEST_F(ReadCase, ShellThicknessMustBePositive) {
  const std::string msg = error_of(kShellBase.substr(0, kShellBase.rfind("shell_sections")) +
                                   "shell_sections: {plate: {thickness: 0, material: steel}}\n" +
                                   kModal + "nodes: {A: [0, 0, 0]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:37: shell_sections.plate.thickness: 0; expected "
                             "thickness > 0 (m)"));
}

TEST_F(ReadCase, ShellMaterialMustExist) {
  const std::string msg = error_of(kShellBase.substr(0, kShellBase.rfind("shell_sections")) +
                                   "shell_sections: {plate: {thickness: 0.01, material: stel}}\n" +
                                   kModal + "nodes: {A: [0, 0, 0]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:53: shell_sections.plate.material: 'stel'"));
  EXPECT_THAT(msg, HasSubstr("Did you mean 'steel'?"));
}

std::string replace_line(std::string text, const std::string& from, const std::string& to) {
  const auto i = text.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return text.replace(i, from.size(), to);
}

TEST_F(ReadCase, PlatformErrorsNameTheKey) {
  struct Case_ {
    std::string from, to, expected;
  };
  const std::vector<Case_> cases = {
      {"    shell: plate\n", "    shell: plat\n", "case.yaml:9:12: platforms.deck.shell: 'plat'"},
      {"    divisions: [8, 4]\n", "    divisions: [8, 4]\n    element_size: 0.1\n",
       "case.yaml:10:16: platforms.deck.divisions: given with element_size; expected one of "
       "the two"},
      {"    divisions: [8, 4]\n", "    divisions: [8, 0]\n",
       "case.yaml:10:20: platforms.deck.divisions[1]: 0; expected an integer >= 1"},
      {"    divisions: [8, 4]\n", "",
       "case.yaml:6:5: platforms.deck: required key is missing: element_size (m) or "
       "divisions [nx, ny]"},
      {"    node_plane: underside\n", "    node_plane: under\n",
       "case.yaml:11:17: platforms.deck.node_plane: 'under'; expected mid_surface or "
       "underside"},
      {"y: 0, section: rhs", "y: 0.6, section: rhs",
       "case.yaml:13:32: platforms.deck.stiffeners[0].y: 0.6; expected a value in [-0.5, "
       "0.5] (m)"},
      {"edge_beams: {section: rhs,", "edge_beams: {section: gen,",
       "case.yaml:12:27: platforms.deck.edge_beams.section: 'gen' is a general section "
       "without depth"},
      {"    points: {m1: [1, 0.25], tip: [2, 0]}\n", "    points: {m1: [1, 0.25], tip: [2.5, 0]}\n",
       "case.yaml:14:35: platforms.deck.points.tip[0]: 2.5; expected a value in [0, 2] (m)"},
      {"    node_plane: underside\n",
       "    node_plane: underside\n    braces: [{name: b, wall_point: [0, 0, 1], x: 1, y: 0, "
       "section: rhs, material: steel}]\n",
       "case.yaml:12:36: platforms.deck.braces[0].wall_point: [0, 0, 1]; expected a point on "
       "the wall below the deck"},
      {"    node_plane: underside\n", "    node_plane: underside\n    root: {y: [0.7]}\n",
       "case.yaml:12:16: platforms.deck.root.y[0]: 0.7; expected a value in [-0.5, 0.5] (m)"},
      {"    width: 1\n", "    width: 1\n    colour: red\n",
       "case.yaml:8:5: platforms.deck.colour: unknown key"},
  };
  for (const auto& t : cases) {
    const std::string msg = error_of(kShellBase + replace_line(kPlatform, t.from, t.to) + kModal);
    EXPECT_THAT(msg, HasSubstr(t.expected)) << t.to;
  }
}

TEST_F(ReadCase, UnknownPlatformPointListsItsNames) {
  const std::string msg =
      error_of(kShellBase + kPlatform + kModal + "point_masses: [{node: deck.m2, mass: 5}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:16:23: point_masses[0].node: 'deck.m2': platform or "
                             "mesh 'deck' defines no node or set 'm2'"));
  EXPECT_THAT(msg, HasSubstr("deck.m1"));
}

TEST_F(ReadCase, PressureOnAPointIsRejected) {
  const std::string msg = error_of(kShellBase + kPlatform + kModal +
                                   "loads: {p: [{type: pressure, on: deck.tip, pressure: 1}]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:16:34: loads.p[0].on: 'deck.tip' is not a known "
                             "platform, mesh or node set"));
}

TEST_F(ReadCase, PhasedPressureIsNotStatic) {
  const std::string msg =
      error_of(kShellBase + kPlatform +
               "loads: {p: [{type: pressure, on: deck, pressure: 1, phase_deg: 30}]}\n"
               "analyses: [{type: static, loads: [p]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:16:35: analyses[0].loads[0]: 'p' holds a load"));
  EXPECT_THAT(msg, HasSubstr("not a static force"));
}

TEST_F(ReadCase, BoxWithMaxBelowMinIsRejected) {
  const std::string msg = error_of(kShellBase + kPlatform + kModal +
                                   "node_sets: {b: {box: {min: [0, 0, 0], max: [1, -1, 1]}}}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:16:44: node_sets.b.box.max: [1, -1, 1] is below min "
                             "[0, 0, 0] in some coordinate; expected max >= min"));
}

TEST_F(ReadCase, MissingMeshFileIsAnErrorAtTheKey) {
  const std::string msg = error_of(kShellBase +
                                   "meshes: {g: {file: nope.msh, shells: [{group: deck, "
                                   "section: plate}]}}\n" +
                                   kModal);
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:20: meshes.g.file: 'nope.msh': no such file"));
}

TEST_F(ReadCase, UnknownMeshGroupListsTheGroupsFound) {
  const std::string msg = error_of(kShellBase + "meshes: {g: {file: " + kMsh +
                                   ", shells: [{group: dek, section: plate}]}}\n" + kModal);
  EXPECT_THAT(msg, HasSubstr("meshes.g.shells[0].group: 'dek' is not a 2-dimensional physical "
                             "group of"));
  EXPECT_THAT(msg, HasSubstr("groups found: pump_mount_1 (0D)"));
  EXPECT_THAT(msg, HasSubstr("deck (2D). Did you mean 'deck'?"));
}

TEST_F(ReadCase, ErrorInsideTheMshKeepsItsLine) {
  std::ofstream(dir_ / "bad.msh") << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 x\n";
  const std::string msg = error_of(kShellBase +
                                   "meshes: {g: {file: bad.msh, shells: [{group: deck, "
                                   "section: plate}]}}\n" +
                                   kModal);
  EXPECT_THAT(msg, HasSubstr("bad.msh:4:1: $Nodes: found before $Entities"));
}

}  // namespace
}  // namespace tmdfe::study::test
