// Regularised identification from noisy spectra: eight triaxial sensors nearly on one line
// through the CG (0.1 mm off it) observe the moment about that line only weakly, so seeded
// 1 % channel noise ruins the plain least-squares Mx; GCV and the L-curve damp it.
#include <gtest/gtest.h>

#include "identification_rig.h"

namespace tmdfe::inverse {
namespace {

using test::rel_err;

struct NoisyLine {
  std::vector<double> lines;
  ComplexMatrix f;  ///< true inputs, 6 × n_lines: the unbalance at 47 Hz, a tenth elsewhere
  std::vector<ComplexMatrix> h;
  ComplexMatrix y;  ///< noisy responses
  Index at47 = 0;

  explicit NoisyLine(unsigned seed) {
    std::vector<Vec3> pts;
    std::vector<Index> idx;
    const double eps = 1e-4;  // m off the x axis
    for (int k = 0; k < 8; ++k) {
      pts.emplace_back(-0.3 + 0.6 * k / 7.0, eps * ((k * 7) % 3 - 1), eps * ((k * 5) % 3 - 1));
      idx.push_back(k);
    }
    const test::Rig rig = test::make_rig(pts);
    const Matrix s = rig.triaxial(idx);
    for (double hz = 44.0; hz <= 50.0; hz += 0.5) lines.push_back(hz);
    f = ComplexMatrix::Zero(6, static_cast<Index>(lines.size()));
    for (std::size_t j = 0; j < lines.size(); ++j) {
      if (lines[j] == 47.0) at47 = static_cast<Index>(j);
      f.col(static_cast<Index>(j)) = (lines[j] == 47.0 ? 1.0 : 0.1) * test::unbalance();
    }
    h = receptance(rig.sys, s, rig.inputs, lines);
    const ComplexMatrix y0 = test::synthesise(rig, s, lines, f);
    const double rms = y0.col(at47).norm() / std::sqrt(static_cast<double>(s.rows()));
    y = y0 + test::complex_noise(y0.rows(), y0.cols(), 0.01 * rms, seed);
  }
  LoadSpectrum run(Regularisation method) const {
    IdentificationOptions opt;
    opt.method = method;
    return identify(lines, h, y, opt);
  }
};

TEST(IdentificationNoise, GcvAndLCurveBeatPlainLeastSquares) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const NoisyLine p(seed);
    const LoadSpectrum plain = p.run(Regularisation::none);
    const double e0 = rel_err(plain.inputs.col(p.at47), p.f.col(p.at47));
    EXPECT_GT(e0, 0.1) << "seed " << seed << ": the layout should make plain LS poor";
    EXPECT_GT(plain.lines[p.at47].condition, 5e3);
    EXPECT_EQ(plain.lines[p.at47].lambda, 0.0);
    for (Regularisation method : {Regularisation::gcv, Regularisation::l_curve}) {
      const LoadSpectrum reg = p.run(method);
      const LineReport& line = reg.lines[p.at47];
      const double e = rel_err(reg.inputs.col(p.at47), p.f.col(p.at47));
      EXPECT_GT(line.lambda, 0.0) << to_string(method);
      EXPECT_EQ(line.solve, LineSolve::regularised);
      EXPECT_LT(e, 0.3 * e0) << "seed " << seed << " " << to_string(method);
      EXPECT_LT(e, 0.03) << "seed " << seed << " " << to_string(method);
      // Regularisation costs residual: more than plain LS, but of the noise's size.
      EXPECT_GE(line.residual_norm, plain.lines[p.at47].residual_norm);
      EXPECT_LT(line.residual_norm, 0.05 * line.response_norm);
      for (int c = 0; c < 3; ++c) {
        const double ref = std::abs(p.f(c, p.at47));
        EXPECT_NEAR(std::abs(reg.inputs(c, p.at47)), ref, 0.02 * ref) << c;
      }
    }
  }
}

/// Tones of input `c` and above.
std::vector<Tone> tones_of(const LoadSpectrum& s, Index first, Index last) {
  ToneOptions topt;
  topt.threshold = 1.0;  // N or N·m
  std::vector<Tone> out;
  for (const Tone& t : dominant_tones(s, topt)) {
    if (t.input >= first && t.input <= last) out.push_back(t);
  }
  return out;
}

TEST(IdentificationNoise, TonesOfTheRegularisedSpectrumWithinTwoPercent) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const NoisyLine p(seed);
    for (Regularisation method : {Regularisation::gcv, Regularisation::l_curve}) {
      const std::vector<Tone> tones = tones_of(p.run(method), 0, 2);
      ASSERT_EQ(tones.size(), 3u) << "seed " << seed << " " << to_string(method);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(tones[c].input, c);
        EXPECT_EQ(tones[c].frequency_hz, 47.0);
        const Complex ref = p.f(c, p.at47);
        EXPECT_NEAR(tones[c].amplitude, std::abs(ref), 0.02 * std::abs(ref));
        EXPECT_NEAR(tones[c].phase, std::arg(ref), 0.02);
      }
    }
  }
}

TEST(IdentificationNoise, LCurveRemovesSpuriousMomentTones) {
  // Off the 47 Hz line the forces are ten times smaller and the noise the same: plain least
  // squares turns the noise into "moment tones" of several N·m. Per-line GCV with 24
  // channels sometimes under-regularises such a line; the L-curve corner does not here.
  for (unsigned seed : {1u, 2u, 3u}) {
    const NoisyLine p(seed);
    EXPECT_GE(tones_of(p.run(Regularisation::none), 3, 5).size(), 3u) << seed;
    EXPECT_EQ(tones_of(p.run(Regularisation::l_curve), 3, 5).size(), 0u) << seed;
  }
}

}  // namespace
}  // namespace tmdfe::inverse
