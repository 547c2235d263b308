// Static analysis through the study layer: case text → read_case → build_model →
// build_system → run_analyses, checked against closed forms and equilibrium.
#include <cmath>

#include "read_case_fixture.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study::test {
namespace {

// 1 m steel cantilever along x, 10 mm wide (y) × 20 mm high (z), clamped at the root.
const std::string kCantilever =
    "materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}}\n"
    "sections: {flat: {shape: rectangle, b: 0.010, h: 0.020}}\n"
    "nodes: {root: [0, 0, 0], tip: [1, 0, 0]}\n"
    "members: [{from: root, to: tip, section: flat, material: steel, elements: 20}]\n"
    "supports: [{nodes: [root], fix: all}]\n";

constexpr double E = 210e9, nu = 0.3, rho = 7850, b = 0.010, h = 0.020, L = 1.0;
constexpr double A = b * h, Iy = b * h * h * h / 12;  // bending in the x–z plane
const double G = E / (2 * (1 + nu));
const double kappa = 10 * (1 + nu) / (12 + 11 * nu);  // Cowper, rectangle

class Static : public ReadCase {
 protected:
  RunResults run(const std::string& text) {
    c_ = read_case(write(text));
    m_ = build_model(c_);
    s_ = std::make_unique<System>(build_system(c_, m_));
    return run_analyses(c_, {}, m_, *s_, {});
  }
  Case c_;
  BuiltModel m_;
  std::unique_ptr<System> s_;
};

TEST_F(Static, TipLoadGivesTimoshenkoDeflectionAndRootReaction) {
  const double P = 100.0;
  const RunResults r = run(kCantilever +
                           "loads: {tip_load: [{type: force, at: tip, force: [0, 0, -100]}]}\n"
                           "analyses: [{type: static, loads: [tip_load], "
                           "outputs: [{at: tip, directions: [z, ry]}]}]\n");
  ASSERT_EQ(r.statics.size(), 1u);
  const StaticRun& st = r.statics[0];
  const double bending = P * L * L * L / (3 * E * Iy), shear = P * L / (kappa * G * A);
  ASSERT_EQ(st.outputs.size(), 2u);
  EXPECT_NEAR(st.outputs[0].value, -(bending + shear), 1e-9 * bending);
  EXPECT_NEAR(st.outputs[1].value, P * L * L / (2 * E * Iy), 1e-9 * P * L * L / (2 * E * Iy));
  ASSERT_EQ(st.reactions.size(), 1u);
  EXPECT_EQ(st.reactions[0].kind, "support");
  EXPECT_NEAR(st.reactions[0].value(2), P, 1e-8 * P);
  EXPECT_NEAR(st.reactions[0].value(4), -P * L, 1e-8 * P);  // M_y at the root balances P·L
  EXPECT_LT(st.equilibrium_error, 1e-10);
  EXPECT_EQ(st.max_displacement_node, "tip");
}

TEST_F(Static, SelfWeightGivesTheUniformLoadDeflection) {
  const RunResults r = run(kCantilever +
                           "analyses: [{type: static, gravity: [0, 0, -9.81], "
                           "outputs: [{at: tip, directions: [z]}]}]\n");
  const StaticRun& st = r.statics[0];
  const double w = rho * A * 9.81;  // N/m
  const double bending = w * std::pow(L, 4) / (8 * E * Iy), shear = w * L * L / (2 * kappa * G * A);
  // Consistent loads (M times the rigid translation) make the nodal deflection exact.
  EXPECT_NEAR(st.outputs[0].value, -(bending + shear), 1e-7 * bending);
  EXPECT_NEAR(st.reaction_total(2), w * L, 1e-9 * w * L);
  EXPECT_LT(st.equilibrium_error, 1e-10);
}

TEST_F(Static, PumpWeightIsCarriedByItsMountsToGround) {
  // 65 kg body on four mounts to ground: sag m g / Σk_z, reactions sum to the weight.
  const RunResults r = run(
      "bodies: {pump: {mass: 65, cg: [0, 0, 0.3], inertia: [2.32, 2.32, 0.73], points: "
      "{m1: [-0.15, -0.15, 0], m2: [0.15, -0.15, 0], m3: [-0.15, 0.15, 0], m4: [0.15, 0.15, 0]}}}\n"
      "mounts:\n"
      "  - {between: [pump.m1, ground], k: [1.0e5, 2.375e5, 2.375e5]}\n"
      "  - {between: [pump.m2, ground], k: [1.0e5, 2.375e5, 2.375e5]}\n"
      "  - {between: [pump.m3, ground], k: [1.0e5, 2.375e5, 2.375e5]}\n"
      "  - {between: [pump.m4, ground], k: [1.0e5, 2.375e5, 2.375e5]}\n"
      "analyses: [{type: static, gravity: [0, 0, -9.81], outputs: [{at: pump, directions: [x, z]}]}]\n");
  const StaticRun& st = r.statics[0];
  EXPECT_NEAR(st.outputs[1].value, -65 * 9.81 / 9.5e5, 1e-12);
  EXPECT_NEAR(st.outputs[0].value, 0.0, 1e-15);
  ASSERT_EQ(st.reactions.size(), 4u);
  for (const NodeReaction& nr : st.reactions) {
    EXPECT_EQ(nr.kind, "mount");
    EXPECT_NEAR(nr.value(2), 65 * 9.81 / 4, 1e-9);
  }
  EXPECT_LT(st.equilibrium_error, 1e-12);
}

TEST_F(Static, HarmonicLoadsAreRejected) {
  const std::string text =
      kCantilever +
      "loads: {spin: [{type: unbalance, at: tip, mass_eccentricity: 1e-4, axis: [1, 0, 0]}]}\n"
      "analyses: [{type: static, loads: [spin]}]\n";
  EXPECT_THAT(error_of(text), ::testing::HasSubstr(
                                  "case.yaml:7:35: analyses[0].loads[0]: 'spin' holds a load (line 6, column 16) "));
  EXPECT_THAT(error_of(text), ::testing::HasSubstr("not a static force"));
}

TEST_F(Static, StaticWithoutLoadsIsRejected) {
  EXPECT_THAT(error_of(kCantilever + "analyses: [{type: static}]\n"),
              ::testing::HasSubstr("case.yaml:6:12: analyses[0]: a static analysis without loads"));
}

TEST_F(Static, StaticOutputsAreDisplacements) {
  EXPECT_THAT(error_of(kCantilever +
                       "analyses: [{type: static, gravity: [0, 0, -9.81], outputs: "
                       "[{at: tip, directions: [z], quantity: velocity}]}]\n"),
              ::testing::HasSubstr("expected displacement outputs in a static analysis"));
}

}  // namespace
}  // namespace tmdfe::study::test
