// Model updating (inverse/model_updating.h) on spring–mass chains whose modes come from a
// dense generalised eigen solve and whose derivatives are Fox–Kapoor's dλ/dk = φᵀ(∂K/∂k)φ
// (checked against the 2-DOF closed form and against central differences below).
#include "inverse/model_updating.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "common/error.h"

namespace tmdfe::inverse {
namespace {

/// A chain of masses on springs. spring i joins node a_i to node b_i (b_i = -1: ground);
/// parameter k of spring i is p[param_of[i]] when param_of[i] >= 0, else fixed_k[i].
struct Chain {
  std::vector<double> masses;
  std::vector<std::pair<int, int>> springs;  ///< (a, b), b = -1 for ground
  std::vector<int> param_of;
  std::vector<double> fixed_k;

  Index n() const { return static_cast<Index>(masses.size()); }
  double k(std::size_t i, const Vector& p) const {
    return param_of[i] >= 0 ? p[param_of[i]] : fixed_k[i];
  }
  /// ∂K/∂k of spring i (the stiffness pattern at unit rate: K is linear in each k).
  Matrix unit_k(std::size_t i) const {
    Matrix K = Matrix::Zero(n(), n());
    const auto [a, b] = springs[i];
    K(a, a) += 1;
    if (b >= 0) K(b, b) += 1, K(a, b) -= 1, K(b, a) -= 1;
    return K;
  }

  UpdatingModes modes(const Vector& p) const {
    Matrix K = Matrix::Zero(n(), n());
    for (std::size_t i = 0; i < springs.size(); ++i) K += k(i, p) * unit_k(i);
    const Matrix M = Vector(Eigen::Map<const Vector>(masses.data(), n())).asDiagonal();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(K, M);
    UpdatingModes out;
    const Vector& lam = es.eigenvalues();
    const Matrix& phi = es.eigenvectors();  // M-normalised
    out.frequencies_hz = lam.cwiseSqrt() / (2 * std::numbers::pi);
    out.dfreq_hz = Matrix::Zero(n(), p.size());
    for (std::size_t i = 0; i < springs.size(); ++i) {
      if (param_of[i] < 0) continue;
      const Matrix dK = unit_k(i);
      for (Index m = 0; m < n(); ++m) {
        // df/dk = dλ/dk / (8π² f)
        const double dlam = phi.col(m).dot(dK * phi.col(m));
        out.dfreq_hz(m, param_of[i]) += dlam / (8 * std::numbers::pi * std::numbers::pi * out.frequencies_hz[m]);
      }
    }
    out.shapes = phi;
    out.tracking = phi;
    out.mode_data = phi.transpose().cwiseAbs();  // |φ| per mode and DOF (pairing rules)
    return out;
  }
};

/// A 3-DOF fixed–free chain with springs k0 (ground–0), k1 (0–1), k2 (1–2), all parameters.
Chain three_chain() {
  return {{2.0, 1.5, 1.0}, {{0, -1}, {1, 0}, {2, 1}}, {0, 1, 2}, {0, 0, 0}};
}

/// An isolated oscillator (node 0, spring ka to ground) beside a 2-DOF chain (nodes 1, 2):
/// two uncoupled families, so the isolated mode crosses the chain's modes as ka changes.
Chain crossing_chain() {
  return {{1.0, 1.0, 1.0}, {{0, -1}, {1, -1}, {2, 1}}, {0, 1, 2}, {0, 0, 0}};
}

PairingRule nth_mode(Index n) {
  return [n](const UpdatingModes& m) { return n < m.frequencies_hz.size() ? n : Index(-1); };
}

/// Targets "mode 1" … "mode n" at the first n of frequencies_hz, paired by order, with
/// weights 1 + step·j.
std::vector<UpdatingTarget> ordered_targets(const Vector& frequencies_hz, Index n,
                                            double step = 0) {
  std::vector<UpdatingTarget> targets;
  for (Index j = 0; j < n; ++j) {
    targets.push_back(
        {"mode " + std::to_string(j + 1), frequencies_hz[j], 1.0 + step * j, {}, {}, nth_mode(j)});
  }
  return targets;
}

/// The lowest mode whose largest |φ| is at `dof`, the `order`-th such (1-based).
PairingRule dominant_at(Index dof, int order) {
  return [dof, order](const UpdatingModes& m) {
    int seen = 0;
    for (Index i = 0; i < m.mode_data.rows(); ++i) {
      Index at = 0;
      m.mode_data.row(i).maxCoeff(&at);
      if (at == dof && ++seen == order) return i;
    }
    return Index(-1);
  };
}

std::vector<UpdatingParameter> params_around(const Vector& start, double lo, double hi) {
  std::vector<UpdatingParameter> out;
  for (Index k = 0; k < start.size(); ++k) {
    out.push_back({"k" + std::to_string(k), start[k], lo * start[k], hi * start[k]});
  }
  return out;
}

double max_rel_error(const Vector& a, const Vector& b) {
  return (a - b).cwiseQuotient(b).cwiseAbs().maxCoeff();
}

TEST(ModelUpdatingFixture, ChainMatchesTwoDofClosedForm) {
  // m1 = m2 = m, k1 = k2 = k fixed–free: ω² = (3 ∓ √5)/2 · k/m.
  const Chain c{{3.0, 3.0}, {{0, -1}, {1, 0}}, {0, 1}, {0, 0}};
  const double k = 1.2e4, m = 3.0;
  const UpdatingModes modes = c.modes(Vector::Constant(2, k));
  const double f1 = std::sqrt((3 - std::sqrt(5.0)) / 2 * k / m) / (2 * std::numbers::pi);
  const double f2 = std::sqrt((3 + std::sqrt(5.0)) / 2 * k / m) / (2 * std::numbers::pi);
  EXPECT_NEAR(modes.frequencies_hz[0] / f1, 1.0, 1e-13);
  EXPECT_NEAR(modes.frequencies_hz[1] / f2, 1.0, 1e-13);
}

TEST(ModelUpdatingFixture, DerivativesMatchCentralDifferences) {
  const Chain c = three_chain();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5e4, 3e4);
  const Vector p{{u(rng), u(rng), u(rng)}};
  const Matrix d = c.modes(p).dfreq_hz;
  double worst = 0;
  for (Index k = 0; k < 3; ++k) {
    const double h = 1e-5 * p[k];
    Vector pp = p, pm = p;
    pp[k] += h, pm[k] -= h;
    const Vector fd = (c.modes(pp).frequencies_hz - c.modes(pm).frequencies_hz) / (2 * h);
    worst = std::max(worst, ((fd - d.col(k)).cwiseAbs() / d.col(k).cwiseAbs().maxCoeff()).maxCoeff());
  }
  std::printf("dfreq vs central differences: max relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-7);
}

TEST(ModelUpdating, RecoversStiffnessesFromTheirOwnFrequencies) {
  const Chain c = three_chain();
  const Vector truth{{2.0e4, 1.5e4, 1.0e4}};
  const UpdatingModes measured = c.modes(truth);
  const std::vector<UpdatingTarget> targets = ordered_targets(measured.frequencies_hz, 3);
  const Vector start{{1.3e4, 2.1e4, 0.8e4}};
  const UpdatingResult r = update_parameters([&](const Vector& p) { return c.modes(p); },
                                             params_around(start, 0.2, 5.0), targets);
  const double err = max_rel_error(r.solution, truth);
  std::printf("chain: start error %.3g, recovered to %.2e relative in %d iterations (%d calls); "
              "frequency errors before %.3g %%, after %.2e %%\n",
              max_rel_error(start, truth), err, r.iterations, r.n_evaluations,
              r.error_start_percent.cwiseAbs().maxCoeff(), r.error_percent.cwiseAbs().maxCoeff());
  EXPECT_LT(err, 1e-6);
  EXPECT_LT(r.error_percent.cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(r.error_start_percent.cwiseAbs().maxCoeff(), 5.0);
  EXPECT_TRUE(r.at_bounds.empty());
  EXPECT_EQ(r.status, "Ipopt: optimal solution found");
  EXPECT_GT(r.tracking_mac.minCoeff(), 0.6);
}

TEST(ModelUpdating, BoundsHoldAndTheBoundedFitAgreesWithTheReducedFit) {
  // k0's upper bound below its true value: the fit must stop at the bound, and the other two
  // stiffnesses must equal a two-parameter fit with k0 fixed at that bound (a second route).
  const Chain c = three_chain();
  const Vector truth{{2.0e4, 1.5e4, 1.0e4}};
  const UpdatingModes measured = c.modes(truth);
  const std::vector<UpdatingTarget> targets = ordered_targets(measured.frequencies_hz, 3, 1.0);
  std::vector<UpdatingParameter> params = params_around(Vector{{1.5e4, 1.2e4, 1.2e4}}, 0.2, 5.0);
  params[0].upper = 1.6e4;
  // The residual is not zero here: converge past the default acceptable stop (1e-6) so the
  // two routes can be compared well below the 1e-6 asserted.
  UpdatingOptions tight;
  tight.acceptable_tol = 1e-10;
  const UpdatingResult r = update_parameters([&](const Vector& p) { return c.modes(p); },
                                             params, targets, tight);
  for (Index k = 0; k < 3; ++k) {
    EXPECT_GE(r.solution[k], params[k].lower);
    EXPECT_LE(r.solution[k], params[k].upper);
  }
  EXPECT_NEAR(r.solution[0] / 1.6e4, 1.0, 1e-8);
  ASSERT_EQ(r.at_bounds.size(), 1u);
  EXPECT_EQ(r.at_bounds[0], "k0=upper");
  EXPECT_GT(r.error_percent.cwiseAbs().maxCoeff(), 0.1);  // cannot match with k0 held low

  const std::vector<UpdatingParameter> two = {params[1], params[2]};
  const UpdatingResult r2 = update_parameters(
      [&](const Vector& q) {
        UpdatingModes m = c.modes(Vector{{1.6e4, q[0], q[1]}});
        m.dfreq_hz = Matrix(m.dfreq_hz.rightCols(2));
        return m;
      },
      two, targets, tight);
  const double diff = std::max(std::abs(r.solution[1] / r2.solution[0] - 1),
                               std::abs(r.solution[2] / r2.solution[1] - 1));
  std::printf("bounded fit: k0 = %.9g (bound 1.6e4), k1, k2 vs fixed-k0 fit: %.2e relative "
              "(%s, %d iterations)\n",
              r.solution[0], diff, r.status.c_str(), r.iterations);
  EXPECT_LT(diff, 1e-6);
}

/// Targets of the crossing chain at `truth`: the isolated mode (largest |φ| at DOF 0) and the
/// chain's two modes, by rules evaluated at the start.
std::vector<UpdatingTarget> crossing_targets(const Chain& c, const Vector& truth) {
  const UpdatingModes m = c.modes(truth);
  std::vector<UpdatingTarget> t;
  // At truth: isolated mode between the chain's two.
  const Index iso = dominant_at(0, 1)(m);
  std::vector<Index> chain;
  for (Index i = 0; i < 3; ++i) {
    if (i != iso) chain.push_back(i);
  }
  t.push_back({"isolated", m.frequencies_hz[iso], 1.0, {}, {}, dominant_at(0, 1)});
  // Chain modes: not dominated by DOF 0; the lowest and the highest of them.
  auto chain_mode = [](int which) {
    return [which](const UpdatingModes& mm) {
      int seen = 0;
      for (Index i = 0; i < mm.mode_data.rows(); ++i) {
        Index at = 0;
        mm.mode_data.row(i).maxCoeff(&at);
        if (at != 0 && seen++ == which) return i;
      }
      return Index(-1);
    };
  };
  t.push_back({"chain 1", m.frequencies_hz[chain[0]], 1.0, {}, {}, chain_mode(0)});
  t.push_back({"chain 2", m.frequencies_hz[chain[1]], 1.0, {}, {}, chain_mode(1)});
  return t;
}

TEST(ModelUpdating, TracksModesThroughACrossing) {
  const Chain c = crossing_chain();
  // Truth: isolated mode at √(4e4)/2π ≈ 31.8 Hz between the chain's ≈ 14.6 and 42.6 Hz.
  // Start: ka = 4e3 puts it at ≈ 10.1 Hz, below the chain's first mode (≈ 15.4 Hz).
  const Vector truth{{4.0e4, 2.0e4, 3.0e4}};
  const Vector start{{4.0e3, 2.4e4, 2.6e4}};
  const std::vector<UpdatingTarget> targets = crossing_targets(c, truth);
  const auto model = [&](const Vector& p) { return c.modes(p); };
  const UpdatingResult r = update_parameters(model, params_around(start, 0.05, 20.0), targets);
  const double err = max_rel_error(r.solution, truth);
  std::printf("crossing: isolated mode paired with pool mode %d at the start, %d at the end; "
              "recovered to %.2e relative, smallest tracking MAC %.6f\n",
              static_cast<int>(r.mode_start[0] + 1), static_cast<int>(r.mode[0] + 1), err, r.tracking_mac.minCoeff());
  EXPECT_EQ(r.mode_start[0], 0);  // lowest at the start
  EXPECT_EQ(r.mode[0], 1);        // second at the solution: the order swapped
  EXPECT_EQ(r.mode_start[1], 1);
  EXPECT_EQ(r.mode[1], 0);
  EXPECT_LT(err, 1e-6);

  // The same fit keeping the start's pool indices cannot match (mode 1 ≤ mode 2 in the pool).
  UpdatingOptions fixed;
  fixed.track_modes = false;
  bool wrong = true;
  try {
    const UpdatingResult u = update_parameters(model, params_around(start, 0.05, 20.0), targets,
                                               fixed);
    wrong = max_rel_error(u.solution, truth) > 1e-3;
    std::printf("crossing without tracking: parameter error %.3g, worst frequency error %.3g %%\n",
                max_rel_error(u.solution, truth), u.error_percent.cwiseAbs().maxCoeff());
  } catch (const NumericalError& e) {
    std::printf("crossing without tracking: %s\n", e.what());
  }
  EXPECT_TRUE(wrong);
}

TEST(ModelUpdating, PairsByMeasuredShapes) {
  // Targets carry the true mode shapes (scaled by −3: MAC ignores scale), listed in an order
  // unrelated to frequency; at the start the isolated mode is the lowest, at the truth the
  // second, so pairing by frequency order would be wrong.
  const Chain c = crossing_chain();
  const Vector truth{{4.0e4, 2.0e4, 3.0e4}};
  const UpdatingModes m = c.modes(truth);
  std::vector<UpdatingTarget> targets;
  for (Index i : {2, 0, 1}) {
    UpdatingTarget t{"shape " + std::to_string(i), m.frequencies_hz[i], 1.0, {0, 1, 2}, {}, {}};
    t.shape = -3 * m.shapes.col(i);
    targets.push_back(t);
  }
  const Vector start{{4.0e3, 2.4e4, 2.6e4}};
  const UpdatingResult r = update_parameters([&](const Vector& p) { return c.modes(p); },
                                             params_around(start, 0.05, 20.0), targets);
  const double err = max_rel_error(r.solution, truth);
  std::printf("shape pairing: recovered to %.2e relative; shape MAC at start %.3f %.3f %.3f, "
              "at the end %.9f %.9f %.9f\n",
              err, r.shape_mac_start[0], r.shape_mac_start[1], r.shape_mac_start[2],
              r.shape_mac[0], r.shape_mac[1], r.shape_mac[2]);
  EXPECT_LT(err, 1e-6);
  for (Index j = 0; j < 3; ++j) EXPECT_NEAR(r.shape_mac[j], 1.0, 1e-9);
  EXPECT_EQ(r.mode[0], 2);
  EXPECT_EQ(r.mode[1], 0);
  EXPECT_EQ(r.mode[2], 1);
}

TEST(ModelUpdating, RefusesBadArguments) {
  const Chain c = three_chain();
  const std::vector<UpdatingTarget> targets = {
      {"a", 10.0, 1.0, {}, {}, nth_mode(0)}, {"b", 20.0, 1.0, {}, {}, nth_mode(1)}};
  std::vector<UpdatingParameter> p = {{"k0", 1e4, 1e3, 1e5}, {"k1", 1e4, 1e3, 1e5}};
  auto expect_input = [&](std::vector<UpdatingParameter> ps, std::vector<UpdatingTarget> ts,
                          const std::string& needle) {
    try {
      update_parameters(
          [&](const Vector& q) {
            Vector full{{q[0], q.size() > 1 ? q[1] : 1e4, 1e4}};
            UpdatingModes m = c.modes(full);
            m.dfreq_hz = Matrix(m.dfreq_hz.leftCols(q.size()));
            return m;
          },
          ps, ts);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto q = p;
  q[0].lower = q[0].upper;
  expect_input(q, targets, "expected finite lower < upper");
  q = p;
  q[1].start = 2e5;
  expect_input(q, targets, "outside its bounds");
  auto t = targets;
  t[1].frequency_hz = 0;
  expect_input(p, t, "expected > 0");
  expect_input({p[0], p[1], {"k2", 1e4, 1e3, 1e5}}, targets, "at most as many parameters");
  t = targets;
  t[0].rule = nullptr;
  expect_input(p, t, "neither a measured shape nor a rule");
}

TEST(ModelUpdating, NumericalFailuresAreErrors) {
  const Chain c = three_chain();
  const Vector truth{{2.0e4, 1.5e4, 1.0e4}};
  const UpdatingModes measured = c.modes(truth);
  const std::vector<UpdatingTarget> targets = ordered_targets(measured.frequencies_hz, 3);
  const auto params = params_around(Vector{{1.3e4, 2.1e4, 0.8e4}}, 0.2, 5.0);
  const auto model = [&](const Vector& p) { return c.modes(p); };
  auto expect_numerical = [&](const UpdatingModel& mdl, const std::vector<UpdatingTarget>& ts,
                              const UpdatingOptions& o, const std::string& needle) {
    try {
      update_parameters(mdl, params, ts, o);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  UpdatingOptions one;
  one.max_iterations = 1;
  expect_numerical(model, targets, one, "maximum number of iterations");

  auto t = targets;
  t[2].rule = nth_mode(7);  // beyond the pool
  expect_numerical(model, t, {}, "fits its pairing rule");
  t = targets;
  t[1].rule = nth_mode(0);
  expect_numerical(model, t, {}, "pair with the same mode");

  // A parameter the frequencies do not depend on.
  expect_numerical(
      [&](const Vector& p) {
        UpdatingModes m = c.modes(Vector{{p[0], p[1], 1.0e4}});
        m.dfreq_hz.col(2).setZero();
        return m;
      },
      targets, {}, "not identifiable");

  // A measured shape no mode matches to MAC 0.999.
  t = targets;
  t[0].rule = nullptr;
  t[0].shape_rows = {0, 1, 2};
  t[0].shape = Vector{{1.0, -1.0, 1.0}};
  UpdatingOptions strict;
  strict.min_mac = 0.999;
  expect_numerical(model, t, strict, "with the measured shape");

  // Tracking vectors that change at every call: every trial point loses its pairing.
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  expect_numerical(
      [&](const Vector& p) {
        UpdatingModes m = c.modes(p);
        m.tracking = Matrix::NullaryExpr(40, 3, [&] { return g(rng); });
        return m;
      },
      targets, {}, "lost mode pairing");
}

}  // namespace
}  // namespace tmdfe::inverse
