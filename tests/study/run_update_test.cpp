// The update analysis on a coarse cantilevered platform: the deck thickness and the edge
// beams' depth are recovered from frequencies synthesised by a modal analysis of the same
// case at the true values (a separate code path: run_analyses' modal run), paired by
// dominant direction or by measured shapes; results.json and the snippet file; and the
// input errors of `type: update`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "study/build/build_model.h"
#include "study/analyses/run_case.h"
#include "study/results/write_results.h"

namespace tmdfe::study {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr double kTrueThickness = 0.006, kTrueDepth = 0.12;
constexpr double kStartThickness = 0.0075, kStartDepth = 0.10;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

/// A 2.4 × 1.6 m deck (6 × 4 shells) on edge beams and a tip cross beam, clamped at x = 0.
/// Line 1 is the title; the analyses follow the platform.
std::string platform_case(double thickness, double depth, const std::string& analyses) {
  return "title: coarse platform\n"
         "materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}}\n"
         "sections:\n"
         "  rhs120: {shape: rect_hollow, b: 0.06, h: " + num(depth) + ", t: 0.004}\n"
         "  rhs100: {shape: rect_hollow, b: 0.05, h: 0.10, t: 0.004}\n"
         "shell_sections: {plate: {thickness: " + num(thickness) + ", material: steel}}\n"
         "platforms:\n"
         "  platform:\n"
         "    length: 2.4\n"
         "    width: 1.6\n"
         "    shell: plate\n"
         "    divisions: [6, 4]\n"
         "    node_plane: underside\n"
         "    edge_beams: {section: rhs120, material: steel}\n"
         "    cross_beams: [{name: cross_tip, x: 2.4, section: rhs100, material: steel}]\n"
         "    root: edge\n"
         "    points: {tip_neg: [2.4, -0.8], tip_pos: [2.4, 0.8], mid_neg: [1.2, -0.8],\n"
         "             mid_pos: [1.2, 0.8], tip: [2.4, 0]}\n"
         "analyses:\n" + analyses;
}

const std::string kParameters =
    "    parameters:\n"
    "      - {region: platform.deck, property: thickness, lower: 0.003, upper: 0.012}\n"
    "      - {section: rhs120, property: h, lower: 0.06, upper: 0.2}\n";

class UpdatePlatform : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("tmdfe_update_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) const {
    const fs::path p = dir_ / "case.yaml";
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string error_of(const std::string& text) const {
    try {
      const Case c = read_case(write(text));
      const BuiltModel m = build_model(c);
      run_analyses(c, {}, m, build_system(c, m), {});
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return "";
  }

  /// The true platform's modes (a plain modal analysis).
  struct Truth {
    Case c;
    BuiltModel m;
    System s;
    ModalRun modal;
  };
  Truth truth() const {
    Case c = read_case(write(platform_case(kTrueThickness, kTrueDepth,
                                           "  - {type: modal, modes: 12}\n")));
    BuiltModel m = build_model(c);
    System s = build_system(c, m);
    RunResults r = run_analyses(c, {}, m, s, {});
    return {std::move(c), std::move(m), std::move(s), std::move(r.modal.at(0))};
  }

  /// Pool index of the order-th mode whose largest translational effective-mass fraction is
  /// along dir, in the modal run.
  static Index nth_along(const Truth& t, int dir, int order) {
    int seen = 0;
    for (Index i = 0; i < t.modal.effective_mass.rows(); ++i) {
      Index d = 0;
      (t.modal.effective_mass.row(i).head(3).cwiseQuotient(t.s.mass.free_mass.head(3).transpose()))
          .maxCoeff(&d);
      if (d == dir && ++seen == order) return i;
    }
    throw std::logic_error("no such mode");
  }

  RunResults run(const std::string& text, Case* out_case = nullptr) const {
    Case c = read_case(write(text));
    const BuiltModel m = build_model(c);
    const System s = build_system(c, m);
    RunResults r = run_analyses(c, {}, m, s, {});
    if (out_case) *out_case = c;
    return r;
  }

  fs::path dir_;
};

TEST_F(UpdatePlatform, RecoversDeckThicknessAndBeamDepthFromDirectionTargets) {
  const Truth t = truth();
  const Index z1 = nth_along(t, 2, 1), y1 = nth_along(t, 1, 1), z2 = nth_along(t, 2, 2);
  const Vector& f = t.modal.result.frequencies_hz;
  const std::string analyses =
      "  - type: update\n"
      "    modes: 12\n" +
      kParameters +
      "    targets:\n"
      "      - {frequency_hz: " + num(f[z1]) + ", direction: z}\n"
      "      - {frequency_hz: " + num(f[y1]) + ", direction: y}\n"
      "      - {frequency_hz: " + num(f[z2]) + ", direction: z, order: 2}\n";
  const RunResults r = run(platform_case(kStartThickness, kStartDepth, analyses));
  ASSERT_EQ(r.updates.size(), 1u);
  const UpdateRun& u = r.updates[0];
  const double et = std::abs(u.result.solution[0] / kTrueThickness - 1);
  const double eh = std::abs(u.result.solution[1] / kTrueDepth - 1);
  std::printf("platform update: z1 %.4f Hz, y1 %.4f Hz, z2 %.4f Hz; start errors %.2f %.2f "
              "%.2f %%; thickness error %.2e, depth error %.2e relative; %d iterations, %d "
              "evaluations, %.2f s\n",
              f[z1], f[y1], f[z2], u.result.error_start_percent[0],
              u.result.error_start_percent[1], u.result.error_start_percent[2], et, eh,
              u.result.iterations, u.result.n_evaluations, u.seconds);
  EXPECT_LT(et, 1e-4);
  EXPECT_LT(eh, 1e-4);
  EXPECT_TRUE(u.matched);
  EXPECT_LT(u.result.error_percent.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT(u.result.error_start_percent.cwiseAbs().maxCoeff(), 2.0);
  EXPECT_THAT(u.snippet, HasSubstr("sections.rhs120.h"));
  EXPECT_THAT(u.snippet, HasSubstr("matched"));
}

TEST_F(UpdatePlatform, PairsByMeasuredShapesIncludingATorsionMode) {
  // The first torsion mode has almost no translational effective mass, so a direction rule
  // would not name it; its measured shape (tip corners moving opposite) does.
  const Truth t = truth();
  const auto row = [&](const std::string& point, int dir) {
    return resolve_node(t.m, PointRef{{}, "platform." + point}) * fem::kDofsPerNode + dir;
  };
  const std::vector<std::string> points = {"tip_neg", "tip_pos", "mid_neg", "mid_pos"};
  Index torsion = -1;
  for (Index i = 0; i < t.modal.modes_full.cols() && torsion < 0; ++i) {
    const double a = t.modal.modes_full(row("tip_neg", 2), i);
    const double b = t.modal.modes_full(row("tip_pos", 2), i);
    if (std::abs(a + b) < 1e-3 * std::abs(a - b)) torsion = i;
  }
  ASSERT_GE(torsion, 0);
  const Index z1 = nth_along(t, 2, 1);
  auto shape = [&](Index mode) {
    std::string s = "[";
    for (const std::string& p : points) {
      s += "{at: platform." + p + ", direction: z, value: " +
           num(t.modal.modes_full(row(p, 2), mode)) + "}, ";
    }
    return s.substr(0, s.size() - 2) + "]";
  };
  const Vector& f = t.modal.result.frequencies_hz;
  const std::string analyses =
      "  - type: update\n"
      "    name: fit\n"
      "    modes: 12\n" +
      kParameters +
      "    targets:\n"
      "      - {frequency_hz: " + num(f[torsion]) + ", shape: " + shape(torsion) + "}\n"
      "      - {frequency_hz: " + num(f[z1]) + ", shape: " + shape(z1) + "}\n";
  Case c;
  const RunResults r = run(platform_case(kStartThickness, kStartDepth, analyses), &c);
  const UpdateRun& u = r.updates.at(0);
  const double et = std::abs(u.result.solution[0] / kTrueThickness - 1);
  const double eh = std::abs(u.result.solution[1] / kTrueDepth - 1);
  std::printf("shape pairing: torsion mode %d (%.4f Hz), bending %d (%.4f Hz); MAC at start "
              "%.4f %.4f, at the end %.8f %.8f; errors %.2e %.2e relative\n",
              static_cast<int>(torsion + 1), f[torsion], static_cast<int>(z1 + 1), f[z1],
              u.result.shape_mac_start[0], u.result.shape_mac_start[1], u.result.shape_mac[0],
              u.result.shape_mac[1], et, eh);
  EXPECT_LT(et, 1e-4);
  EXPECT_LT(eh, 1e-4);
  EXPECT_NEAR(u.result.shape_mac[0], 1.0, 1e-6);
  EXPECT_NEAR(u.result.shape_mac[1], 1.0, 1e-6);

  // results.json entry and the snippet file.
  const BuiltModel m = build_model(c);
  const System s = build_system(c, m);
  const fs::path out = dir_ / "results";
  write_results(c, m, s, r, out);
  std::ifstream jf(out / "results.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_EQ(j["fit"]["type"], "update");
  EXPECT_EQ(j["fit"]["matched"], true);
  EXPECT_NEAR(j["fit"]["parameters"][1]["updated"].get<double>(), kTrueDepth, 1e-4 * kTrueDepth);
  EXPECT_EQ(j["fit"]["targets"][0]["mode"], torsion + 1);
  EXPECT_TRUE(fs::exists(out / "fit_updated.yaml"));
}

TEST_F(UpdatePlatform, NotMatchedIsReportedNotHidden) {
  // Two targets one parameter cannot both meet (the y mode put 5 % above the truth):
  // the fit converges, and the report says which targets are off.
  const Truth t = truth();
  const Index z1 = nth_along(t, 2, 1), y1 = nth_along(t, 1, 1);
  const Vector& f = t.modal.result.frequencies_hz;
  const std::string analyses =
      "  - type: update\n"
      "    modes: 12\n"
      "    tolerance_percent: 0.5\n"
      "    parameters:\n"
      "      - {region: platform.deck, property: thickness, lower: 0.003, upper: 0.012}\n"
      "    targets:\n"
      "      - {frequency_hz: " + num(f[z1]) + ", direction: z}\n"
      "      - {frequency_hz: " + num(1.05 * f[y1]) + ", direction: y}\n";
  const RunResults r = run(platform_case(kStartThickness, kTrueDepth, analyses));
  const UpdateRun& u = r.updates.at(0);
  std::printf("not matched: errors %.3f %.3f %%, %d iterations, %d evaluations, %s\n",
              u.result.error_percent[0], u.result.error_percent[1], u.result.iterations,
              u.result.n_evaluations, u.result.status.c_str());
  EXPECT_FALSE(u.matched);
  EXPECT_FALSE(u.unmatched.empty());
  EXPECT_THAT(u.snippet, HasSubstr("NOT matched"));
}

// ---- input errors ----------------------------------------------------------------------

std::string update_with(const std::string& params, const std::string& targets) {
  return platform_case(kStartThickness, kStartDepth,
                       "  - type: update\n    parameters:\n" + params + "    targets:\n" + targets);
}
const std::string kThickness =
    "      - {region: platform.deck, property: thickness, lower: 0.003, upper: 0.012}\n";
const std::string kTwoTargets =
    "      - {frequency_hz: 14.8, direction: z}\n"
    "      - {frequency_hz: 23.5, direction: y}\n";

TEST_F(UpdatePlatform, UnknownTargetDirection) {
  EXPECT_THAT(error_of(update_with(kThickness, "      - {frequency_hz: 14.8, direction: w}\n")),
              HasSubstr("analyses[0].targets[0].direction: 'w'; expected one of: x, y, z"));
}

TEST_F(UpdatePlatform, TargetFrequencyMustBePositive) {
  EXPECT_THAT(error_of(update_with(kThickness, "      - {frequency_hz: 0, direction: z}\n")),
              HasSubstr("analyses[0].targets[0].frequency_hz: 0; expected frequency_hz > 0 (Hz)"));
}

TEST_F(UpdatePlatform, BoundsAreRequired) {
  EXPECT_THAT(error_of(update_with("      - {region: platform.deck, property: thickness}\n",
                                   kTwoTargets)),
              HasSubstr("analyses[0].parameters[0]: a parameter without lower; expected lower and upper"));
  EXPECT_THAT(error_of(update_with(
                  "      - {region: platform.deck, property: thickness, lower: 0.003}\n",
                  kTwoTargets)),
              HasSubstr("a parameter without upper"));
}

TEST_F(UpdatePlatform, LowerMustBeBelowUpper) {
  EXPECT_THAT(error_of(update_with("      - {region: platform.deck, property: thickness, "
                                   "lower: 0.01, upper: 0.01}\n",
                                   kTwoTargets)),
              HasSubstr("case.yaml:22:74: analyses[0].parameters[0].upper: 0.01; expected upper > "
                        "lower = 0.01"));
}

TEST_F(UpdatePlatform, LowerMustBePositive) {
  EXPECT_THAT(error_of(update_with("      - {region: platform.deck, property: thickness, "
                                   "lower: 0, upper: 0.01}\n",
                                   kTwoTargets)),
              HasSubstr("analyses[0].parameters[0].lower: 0; expected lower > 0"));
}

TEST_F(UpdatePlatform, StartMustLieInsideTheBounds) {
  EXPECT_THAT(error_of(update_with("      - {region: platform.deck, property: thickness, "
                                   "lower: 0.008, upper: 0.012}\n",
                                   kTwoTargets)),
              HasSubstr("case.yaml:22:9: analyses[0].parameters[0]: platform.deck.thickness = "
                        "0.007500 m lies outside [lower, upper]"));
}

TEST_F(UpdatePlatform, MoreParametersThanTargetsIsRefused) {
  EXPECT_THAT(
      error_of(update_with(kThickness + "      - {section: rhs120, property: h, lower: 0.06, "
                                        "upper: 0.2}\n",
                           "      - {frequency_hz: 14.8, direction: z}\n")),
      HasSubstr("analyses[0].parameters: 2 parameters for 1 targets"));
}

TEST_F(UpdatePlatform, OverlappingParametersAreRefused) {
  // E of the whole platform and E of its deck write the same shells
  EXPECT_THAT(error_of(update_with("      - {region: platform, property: E, lower: 1e11, "
                                   "upper: 3e11}\n"
                                   "      - {region: platform.deck, property: E, lower: 1e11, "
                                   "upper: 3e11}\n",
                                   kTwoTargets)),
              HasSubstr("analyses[0].parameters[1]: platform.deck.E sets E of elements that "
                        "platform.E (parameters[0]) also sets"));
}

TEST_F(UpdatePlatform, TargetNeedsDirectionOrShape) {
  EXPECT_THAT(error_of(update_with(kThickness, "      - {frequency_hz: 14.8}\n")),
              HasSubstr("analyses[0].targets[0]: a target without direction or shape"));
  EXPECT_THAT(
      error_of(update_with(kThickness,
                           "      - {frequency_hz: 14.8, direction: z, shape: "
                           "[{at: platform.tip, direction: z, value: 1}, "
                           "{at: platform.tip_neg, direction: z, value: 1}]}\n")),
      HasSubstr("analyses[0].targets[0].direction: 'z' given with shape"));
}

TEST_F(UpdatePlatform, ShapeErrors) {
  EXPECT_THAT(error_of(update_with(kThickness,
                                   "      - {frequency_hz: 14.8, shape: "
                                   "[{at: platform.tip, direction: z, value: 1}]}\n")),
              HasSubstr("analyses[0].targets[0].shape: 1 measured value(s); expected at least 2"));
  EXPECT_THAT(error_of(update_with(kThickness,
                                   "      - {frequency_hz: 14.8, shape: "
                                   "[{at: platform.tip, direction: z, value: 1}, "
                                   "{at: platform.tip, direction: z, value: 2}]}\n")),
              HasSubstr("is listed twice in this shape"));
  EXPECT_THAT(error_of(update_with(kThickness,
                                   "      - {frequency_hz: 14.8, shape: "
                                   "[{at: platform.nowhere, direction: z, value: 1}, "
                                   "{at: platform.tip, direction: q, value: 2}]}\n")),
              HasSubstr("analyses[0].targets[0].shape[0].at"));
}

TEST_F(UpdatePlatform, DuplicateDirectionTarget) {
  EXPECT_THAT(error_of(update_with(kThickness,
                                   "      - {frequency_hz: 14.8, direction: z}\n"
                                   "      - {frequency_hz: 15.8, direction: z, order: 1}\n")),
              HasSubstr("analyses[0].targets[1]: a second target for the z mode of order 1"));
}

TEST_F(UpdatePlatform, ErrorsNameFileLineAndColumn) {
  const std::string msg =
      error_of(update_with(kThickness, "      - {frequency_hz: -3, direction: z}\n"));
  // the target is on line 24 (title on line 1), its value at column 24.
  EXPECT_THAT(msg, HasSubstr("case.yaml:24:24: analyses[0].targets[0].frequency_hz: -3"));
}

}  // namespace
}  // namespace tmdfe::study
