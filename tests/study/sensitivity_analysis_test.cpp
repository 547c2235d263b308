// study::resolve_parameters on a generated platform with a pump on mounts and a bar
// absorber: matrix derivatives against central differences of the whole assembly (so every
// entry a setter touches is listed), offsets and brace nodes following the deck thickness
// and beam depth, dλ/dp against re-solved eigenvalues with MAC tracking; reader errors;
// the sensitivity analysis end to end on a case file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "read_case_fixture.h"
#include "study/build/build_model.h"
#include "study/build/parameters.h"
#include "study/analyses/run_case.h"
#include "study/results/write_results.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;

std::string platform_case(const std::string& node_plane, const std::string& parameters) {
  return "materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}, rubber_steel: {E: 200e9, nu: "
         "0.3, rho: 7800}}\n"
         "sections:\n"
         "  rhs: {shape: rect_hollow, b: 0.06, h: 0.12, t: 0.004}\n"
         "  rhs100: {shape: rect_hollow, b: 0.05, h: 0.10, t: 0.004}\n"
         "  tube: {shape: tube, d: 0.06, t: 0.004}\n"
         "shell_sections: {plate: {thickness: 0.006, material: steel}}\n"
         "platforms:\n"
         "  platform:\n"
         "    length: 1.2\n"
         "    width: 0.8\n"
         "    shell: plate\n"
         "    element_size: 0.2\n"
         "    node_plane: " +
         node_plane +
         "\n"
         "    edge_beams: {section: rhs, material: steel}\n"
         "    cross_beams: [{name: cross_tip, x: 1.2, section: rhs100, material: steel}]\n"
         "    braces: [{name: brace, wall_point: [0, 0.4, -0.6], x: 0.6, y: 0.4, section: "
         "tube, material: steel, elements: 3}]\n"
         "    points: {m1: [0.8, -0.2], m2: [0.8, 0.2], m3: [1.0, -0.2], m4: [1.0, 0.2]}\n"
         "bodies:\n"
         "  pump: {mass: 65, cg: [0.9, 0, 0.3], inertia: [2.3, 2.1, 0.7], points: {m1: [0.8, "
         "-0.2, 0.05], m2: [0.8, 0.2, 0.05], m3: [1.0, -0.2, 0.05], m4: [1.0, 0.2, 0.05]}}\n"
         "mounts:\n"
         "  - {between: [pump.m1, platform.m1], k: [1.0e5, 2.4e5, 2.4e5]}\n"
         "  - {between: [pump.m2, platform.m2], k: [1.0e5, 2.4e5, 2.4e5]}\n"
         "  - {between: [pump.m3, platform.m3], k: [1.0e5, 2.4e5, 2.4e5]}\n"
         "  - {between: [pump.m4, platform.m4], k: [1.0e5, 2.4e5, 2.4e5]}\n"
         "absorbers:\n"
         "  bar_z: {type: bar, at: pump, axis: [1, 0, 0], y_reference: [0, 1, 0], section: "
         "{b: 0.01, d: 0.008}, length: 0.15, material: rubber_steel, elements: 4, tip: {mass: "
         "0.5}, damper: 5}\n"
         "analyses:\n"
         "  - type: sensitivity\n"
         "    modes: 8\n"
         "    parameters:\n" +
         parameters;
}

const std::string kAllParameters =
    "      - {region: platform.deck, property: thickness}\n"  // 0
    "      - {section: rhs, property: h}\n"                   // 1
    "      - {section: tube, property: d}\n"                  // 2
    "      - {region: platform, property: E}\n"               // 3
    "      - {region: platform.edge_beams, property: rho}\n"  // 4
    "      - {mounts: all, property: k_z}\n"                  // 5
    "      - {mounts: 2, property: k_x}\n"                    // 6
    "      - {body: pump, property: mass}\n"                  // 7
    "      - {body: pump, property: Izz}\n"                   // 8
    "      - {absorber: bar_z, property: length}\n"           // 9
    "      - {absorber: bar_z, property: width}\n"            // 10
    "      - {absorber: bar_z, property: tip_mass}\n"         // 11
    "      - {region: platform.cross_tip, property: E}\n";    // 12

class Sensitivity : public ReadCase {
 protected:
  struct Built {
    Case c;
    BuiltModel m;
    std::vector<CaseParameter> p;
  };
  Built build(const std::string& node_plane, const std::string& params = kAllParameters) {
    Built b{read_case(write(platform_case(node_plane, params))), {}, {}};
    b.m = build_model(b.c);
    b.p = resolve_parameters(b.c, b.m, b.c.analyses[0].as<SensitivityAnalysisDef>().parameters);
    return b;
  }
};

double rel(const SparseMatrix& a, const SparseMatrix& b) { return (a - b).norm() / b.norm(); }

TEST_F(Sensitivity, MatrixDerivativesMatchCentralDifferencesOfTheWholeAssembly) {
  for (const char* plane : {"mid_surface", "underside"}) {
    const Built b = build(plane);
    const fem::GlobalMatrices a0 = fem::assemble(b.m.model);
    for (const CaseParameter& cp : b.p) {
      const fem::ModelParameter p = fem_parameter(b.m, cp);
      const fem::GlobalMatrices d = fem::parameter_derivative(b.m.model, p);
      const double h = 1e-5 * std::abs(p.value);
      const fem::GlobalMatrices ap = fem::assemble(fem::with_parameter(b.m.model, p, p.value + h));
      const fem::GlobalMatrices am = fem::assemble(fem::with_parameter(b.m.model, p, p.value - h));
      const SparseMatrix fk = (ap.K - am.K) / (2 * h), fm = (ap.M - am.M) / (2 * h);
      const SparseMatrix fc = (ap.C - am.C) / (2 * h);
      // A matrix that does not depend on p: FD is rounding noise, the derivative exactly 0.
      const double sk = a0.K.norm() / std::abs(p.value), sm = a0.M.norm() / std::abs(p.value);
      const double ek = fk.norm() > 1e-8 * sk ? rel(d.K, fk) : d.K.norm() / sk;
      const double em = fm.norm() > 1e-8 * sm ? rel(d.M, fm) : d.M.norm() / sm;
      std::printf("    %-11s %-28s dK err %.2e  dM err %.2e\n", plane, p.name.c_str(), ek, em);
      EXPECT_LT(ek, 1e-7) << plane << " " << p.name;
      EXPECT_LT(em, 1e-7) << plane << " " << p.name;
      if (fc.norm() > 0) {
        EXPECT_LT(rel(d.C, fc), 1e-7) << plane << " " << p.name;
      }
    }
  }
}

TEST_F(Sensitivity, BeamOffsetsAndBraceNodesFollowThicknessAndDepth) {
  const Built b = build("mid_surface");
  const auto& edge = b.m.beam_regions.at("platform.edge_beam_neg_y");
  const auto& brace = b.m.beam_regions.at("platform.brace");
  // Built: centroid at t/2 + h/2 below the mid-surface nodes.
  EXPECT_NEAR(b.m.model.beams[edge[0]].offset1.z(), -(0.003 + 0.06), 1e-15);
  // Deck 6 → 10 mm, then rhs depth 120 → 140 mm: composes in either order.
  fem::Model m = b.m.model;
  b.p[0].set(m, 0.010);
  b.p[1].set(m, 0.14);
  const double z = -(0.005 + 0.07);
  EXPECT_NEAR(m.beams[edge[0]].offset1.z(), z, 1e-15);
  EXPECT_NEAR(m.beams[edge[0]].offset2.z(), z, 1e-15);
  // The brace meets the positive-y edge beam: its top end follows, and its intermediate
  // nodes stay on the straight line from the wall point to the new top.
  const fem::Beam& top = m.beams[brace.back()];
  EXPECT_NEAR(top.offset2.z(), z, 1e-15);
  const Vec3 wall = m.mesh.x(m.beams[brace.front()].n1);
  const Vec3 end = m.mesh.x(top.n2) + top.offset2;
  for (Index e : brace) {
    const Vec3 x = m.mesh.x(m.beams[e].n2) + (e == brace.back() ? top.offset2 : Vec3::Zero());
    EXPECT_LT((x - wall).cross(end - wall).norm(), 1e-12);
  }
  // The braces keep their own (tube) section when the rhs depth changes.
  EXPECT_EQ(m.beams[brace[0]].section.Iy, b.m.model.beams[brace[0]].section.Iy);
  fem::Model m2 = b.m.model;
  b.p[1].set(m2, 0.14);
  b.p[0].set(m2, 0.010);
  EXPECT_NEAR(m2.beams[edge[0]].offset1.z(), z, 1e-15);
  EXPECT_NEAR(m2.beams[brace.back()].offset2.z(), z, 1e-15);
  // The thickness alone moves the braces' top too (mid_surface).
  fem::Model m3 = b.m.model;
  b.p[0].set(m3, 0.010);
  EXPECT_NEAR(m3.beams[brace.back()].offset2.z(), -(0.005 + 0.06), 1e-15);
  // Underside: the deck's offset follows t/2 and the beams stay.
  const Built u = build("underside");
  fem::Model mu = u.m.model;
  u.p[0].set(mu, 0.010);
  EXPECT_NEAR(mu.shells[0].offset, 0.005, 1e-15);
  EXPECT_NEAR(mu.beams[edge[0]].offset1.z(), u.m.model.beams[edge[0]].offset1.z(), 1e-15);
  // A bar's length moves its nodes; the getter reads the current value back.
  BuiltModel mb = b.m;
  set_parameter(mb, b.p[9], 0.18);
  EXPECT_NEAR(parameter_value(mb, b.p[9]), 0.18, 1e-14);
  set_parameter(mb, b.p[10], 0.012);
  EXPECT_NEAR(parameter_value(mb, b.p[10]), 0.012, 1e-14);
  EXPECT_NEAR(parameter_value(mb, b.p[9]), 0.18, 1e-14);
}

TEST_F(Sensitivity, EigenvalueDerivativesMatchReSolvedEigenvaluesWithMacTracking) {
  const Built b = build("mid_surface");
  const System s = build_system(b.c, b.m);
  const Vector v = parameter_values(b.p);
  const int n = 8;
  const ParameterModes pm = modes_and_sensitivities(b.m, s, b.p, v, n, 1e-6);
  for (std::size_t j = 0; j < b.p.size(); ++j) {
    // One parameter at a time (some of the list overlap: platform.E and cross_tip.E).
    const double h = 1e-4 * std::abs(v(j));
    const std::vector<CaseParameter> one{b.p[j]};
    const ParameterSystem sp = system_at(b.c, b.m, s, one, Vector::Constant(1, v(j) + h));
    const ParameterSystem sm = system_at(b.c, b.m, s, one, Vector::Constant(1, v(j) - h));
    solver::ModalOptions opt;
    opt.n_modes = n + 2;
    const solver::ModalResult rp = solver::solve_modes(sp.system.K, sp.system.M, opt);
    const solver::ModalResult rm = solver::solve_modes(sm.system.K, sm.system.M, opt);
    const auto ip = track_modes(pm.modes, rp.modes, s.M, 0.9);
    const auto im = track_modes(pm.modes, rm.modes, s.M, 0.9);
    double err = 0, scale = 0;
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(ip[i], 0) << b.p[j].name << " mode " << i + 1;
      ASSERT_GE(im[i], 0) << b.p[j].name << " mode " << i + 1;
      const double fd = (rp.eigenvalues(ip[i]) - rm.eigenvalues(im[i])) / (2 * h);
      err = std::max(err, std::abs(fd - pm.dlambda(i, static_cast<Index>(j))));
      scale = std::max(scale, std::abs(fd));
    }
    std::printf("    %-28s dλ/dp vs FD (8 modes): max err / max |FD| = %.2e\n", b.p[j].name.c_str(),
                err / scale);
    EXPECT_LT(err / scale, 1e-5) << b.p[j].name;
  }
}

TEST_F(Sensitivity, ReaderErrorsNameTheFileLineKeyAndRule) {
  auto err = [&](const std::string& params) {
    return error_of(platform_case("underside", params));
  };
  // Parameters start on line 31 of platform_case.
  EXPECT_THAT(err("      - {region: platform, body: pump, property: E}\n"),
              AllOf(HasSubstr("case.yaml:31:"), HasSubstr("analyses[0].parameters[0].body"),
                    HasSubstr("exactly one of region, section, mounts, body, absorber")));
  EXPECT_THAT(err("      - {property: E}\n"),
              AllOf(HasSubstr("case.yaml:31:"), HasSubstr("analyses[0].parameters[0]"),
                    HasSubstr("without a target")));
  EXPECT_THAT(err("      - {region: platfrom, property: E}\n"),
              AllOf(HasSubstr("case.yaml:31:"), HasSubstr("parameters[0].region"),
                    HasSubstr("platfrom"), HasSubstr("Did you mean 'platform'")));
  EXPECT_THAT(err("      - {region: platform.edge_beams, property: thickness}\n"),
              AllOf(HasSubstr("parameters[0].property"), HasSubstr("no shells")));
  EXPECT_THAT(err("      - {section: rhs, property: d}\n"),
              AllOf(HasSubstr("parameters[0].property"), HasSubstr("'d'"),
                    HasSubstr("expected one of: b, h, t")));
  EXPECT_THAT(err("      - {mounts: 4, property: k_z}\n"),
              AllOf(HasSubstr("parameters[0].mounts"), HasSubstr("all or a mount index 0..3")));
  EXPECT_THAT(
      err("      - {mounts: all, property: kz}\n"),
      AllOf(HasSubstr("parameters[0].property"), HasSubstr("expected one of: k_x, k_y, k_z")));
  EXPECT_THAT(err("      - {body: pump, property: Ixy}\n"),
              AllOf(HasSubstr("parameters[0].property"), HasSubstr("mass, Ixx, Iyy, Izz")));
  EXPECT_THAT(
      err("      - {absorber: bar_z, property: diameter}\n"),
      AllOf(HasSubstr("parameters[0].property"), HasSubstr("width, depth, length, tip_mass")));
  EXPECT_THAT(err("      - {body: pump, property: mass, lower: 50}\n"),
              AllOf(HasSubstr("parameters[0].lower"), HasSubstr("unknown key")));
  EXPECT_THAT(err("      - {body: pump, property: mass}\n      - {body: pump, property: mass}\n"),
              AllOf(HasSubstr("case.yaml:32:"), HasSubstr("parameters[1]"),
                    HasSubstr("the same parameter as analyses[0].parameters[0]")));
  EXPECT_THAT(err("      []\n"), HasSubstr("expected at least one parameter"));
  EXPECT_THAT(
      error_of(platform_case("underside", "      - {body: pump, property: mass}\n") +
               "    cluster_tolerance: 0.5\n"),
      AllOf(HasSubstr("analyses[0].cluster_tolerance"), HasSubstr("0 < cluster_tolerance")));
}

TEST_F(Sensitivity, ResolveRejectsMixedMaterialRegions) {
  // E of the whole platform when one of its beams is of another steel: no single value.
  std::string text = platform_case("underside", "      - {region: platform, property: E}\n");
  const std::string from = "cross_tip, x: 1.2, section: rhs100, material: steel";
  text.replace(text.find(from), from.size(),
               "cross_tip, x: 1.2, section: rhs100, material: rubber_steel");
  const Case c = read_case(write(text));
  const BuiltModel m = build_model(c);
  try {
    resolve_parameters(c, m, c.analyses[0].as<SensitivityAnalysisDef>().parameters);
    ADD_FAILURE() << "mixed E accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("case.yaml:31:"), HasSubstr("analyses[0].parameters[0]"),
                                HasSubstr("different E")));
  }
}

TEST(SensitivityAnalysis, CaseFileEndToEnd) {
  const std::string file =
      std::string(TMDFE_SOURCE_DIR) + "/tests/study/sensitivity_cantilever.yaml";
  const Case c = read_case(file);
  const BuiltModel m = build_model(c);
  const System s = build_system(c, m);
  const RunResults r = run_analyses(c, {}, m, s, {});
  ASSERT_EQ(r.sensitivity.size(), 1u);
  const SensitivityRun& run = r.sensitivity[0];
  ASSERT_EQ(run.normalised.rows(), 6);
  ASSERT_EQ(run.normalised.cols(), 3);
  // Closed forms: f ∝ √(E/ρ) for the uniform member.
  const double eE = (run.normalised.col(0).array() - 0.5).abs().maxCoeff();
  const double er = (run.normalised.col(1).array() + 0.5).abs().maxCoeff();
  std::printf("    normalised E: max |s − 0.5| %.2e; ρ: max |s + 0.5| %.2e\n", eE, er);
  EXPECT_LT(eE, 1e-10);
  EXPECT_LT(er, 1e-10);
  // Square section: the bending pairs are clusters (modes 1–2, 3–4, ...), reported.
  ASSERT_GE(run.clusters.size(), 2u);
  EXPECT_EQ(run.clusters[0], (std::vector<int>{0, 1}));
  ASSERT_EQ(run.warnings.size(), run.clusters.size());
  EXPECT_THAT(run.warnings[0], HasSubstr("modes 1–2 are repeated"));
  // Within the first pair, h splits one branch (λ ∝ h², ∂f/∂h = f/h) from the other (0).
  const double f1 = run.frequencies_hz(0);
  EXPECT_NEAR(run.normalised(0, 2), 0.0, 1e-6);
  EXPECT_NEAR(run.normalised(1, 2), 1.0, 5e-3);
  EXPECT_NEAR(run.raw(1, 2), f1 / 0.02, 5e-3 * f1 / 0.02);
  // Result files.
  const auto dir = std::filesystem::path(::testing::TempDir()) / "tmdfe_sensitivity_e2e";
  std::filesystem::remove_all(dir);
  write_results(c, m, s, r, dir);
  std::ifstream jf(dir / "results.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_EQ(j["sens"]["type"], "sensitivity");
  EXPECT_EQ(j["sens"]["parameters"][0]["name"], "arm.E");
  EXPECT_EQ(j["sens"]["normalised"].size(), 6u);
  EXPECT_NEAR(j["sens"]["normalised"][2][0].get<double>(), 0.5, 1e-10);
  EXPECT_EQ(j["sens"]["clusters"][0]["modes"], (nlohmann::json{1, 2}));
  EXPECT_TRUE(std::filesystem::exists(dir / "sens_sensitivity.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tmdfe::study::test
