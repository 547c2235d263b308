// Force identification on the study's rig with exact synthetic spectra: receptance against the
// closed form, exact square solves, least squares with redundant sensors, the study's
// F = D(ω) q route, weights, size and rank errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <numbers>

#include "common/error.h"
#include "identification_rig.h"

namespace tmdfe::inverse {
namespace {

using test::make_rig;
using test::rel_err;
using test::Rig;
using ::testing::HasSubstr;

const std::vector<double> kLines{6.0, 10.0, 15.0, 47.0, 94.0};

/// Sensor points on the body: three not on one line, a fourth redundant one.
const std::vector<Vec3> kPoints{
    {0.20, -0.10, 0.25}, {-0.15, 0.20, 0.30}, {0.05, 0.15, -0.10}, {-0.20, -0.20, 0.15}};

/// Forces at 47 Hz only on kLines' 47 Hz line; other lines carry a smaller mixed load so every
/// line is tested with non-zero data. Columns: lines; rows Fx Fy Fz Mx My Mz.
ComplexMatrix line_loads(bool moments) {
  ComplexMatrix f(6, static_cast<Index>(kLines.size()));
  for (Index j = 0; j < f.cols(); ++j) {
    const double s = kLines[static_cast<std::size_t>(j)] == 47.0 ? 1.0 : 0.3 + 0.1 * j;
    f.col(j) = s * test::unbalance();
    if (moments) {
      f.col(j).tail(3) << Complex(0.4, 0.1) * s, Complex(-0.25, 0.2), Complex(0.0, 0.3 * s);
    }
  }
  return f;
}

TEST(Identification, ReceptanceAtCgEqualsSdofClosedForm) {
  // Mounts in the CG plane: x decouples, H_xx = 1 / (k_x − ω² m + iω c_x).
  const Rig rig = make_rig({});
  const std::vector<ComplexMatrix> h = receptance(rig.sys, rig.reference(), rig.inputs, kLines);
  for (std::size_t j = 0; j < kLines.size(); ++j) {
    const double w = 2 * std::numbers::pi * kLines[j];
    const Complex expected = 1.0 / Complex(test::kKx - w * w * test::kMass, w * test::kCx);
    EXPECT_LT(std::abs(h[j](0, 0) - expected), 1e-12 * std::abs(expected)) << kLines[j];
    EXPECT_LT(std::abs(h[j](0, 1)) + std::abs(h[j](0, 4)), 1e-12 * std::abs(expected));
  }
  // The study's check: 3.0 N along x at 47 Hz gives 5.69e-7 m.
  EXPECT_NEAR(3.0 * std::abs(h[3](0, 0)), 5.69e-7, 0.005e-7);
}

TEST(Identification, SquareAtBodyReferenceIsExact) {
  const Rig rig = make_rig({});
  for (bool moments : {false, true}) {
    const ComplexMatrix f = line_loads(moments);
    const ComplexMatrix y = test::synthesise(rig, rig.reference(), kLines, f);
    const LoadSpectrum s =
        identify(kLines, receptance(rig.sys, rig.reference(), rig.inputs, kLines), y);
    EXPECT_LT(rel_err(s.inputs, f), 1e-10) << moments;
    for (const LineReport& r : s.lines) {
      EXPECT_EQ(r.solve, LineSolve::exact);
      EXPECT_EQ(r.rank, 6);
      EXPECT_EQ(r.lambda, 0.0);
      EXPECT_LT(r.residual_norm, 1e-10 * r.response_norm);
    }
  }
}

TEST(Identification, SquareThreeTwoOnePointSensorsIsExact) {
  // Six single-axis channels: x, y, z at point 0, y, z at point 1, z at point 2.
  const Rig rig = make_rig(kPoints);
  Matrix s(6, rig.sys.n_dofs());
  s << rig.triaxial(0), rig.uniaxial(1, 1), rig.uniaxial(1, 2), rig.uniaxial(2, 2);
  const ComplexMatrix f = line_loads(true);
  const LoadSpectrum id = identify(kLines, receptance(rig.sys, s, rig.inputs, kLines),
                                   test::synthesise(rig, s, kLines, f));
  EXPECT_LT(rel_err(id.inputs, f), 1e-10);
  for (const LineReport& r : id.lines) EXPECT_EQ(r.solve, LineSolve::exact);
}

TEST(Identification, LeastSquaresFromThreeAndFourTriaxialSensors) {
  const Rig rig = make_rig(kPoints);
  const ComplexMatrix f = line_loads(true);
  for (const std::vector<Index>& pts : {std::vector<Index>{0, 1, 2}, {0, 1, 2, 3}}) {
    const Matrix s = rig.triaxial(pts);
    const ComplexMatrix y = test::synthesise(rig, s, kLines, f);
    const std::vector<ComplexMatrix> h = receptance(rig.sys, s, rig.inputs, kLines);
    for (Regularisation method : {Regularisation::none, Regularisation::gcv}) {
      IdentificationOptions opt;
      opt.method = method;
      const LoadSpectrum id = identify(kLines, h, y, opt);
      EXPECT_LT(rel_err(id.inputs, f), 1e-10) << pts.size() << " " << to_string(method);
      for (const LineReport& r : id.lines) {
        EXPECT_NE(r.solve, LineSolve::exact);
        EXPECT_LT(r.residual_norm, 1e-10 * r.response_norm);
      }
    }
  }
}

TEST(Identification, StudyRouteDqEqualsReceptanceRoute) {
  // Route 1: identify from nine channels. Route 2 (the study's Eq. 29): the body's six motions
  // from the same channels by rigid kinematics, then F = D(ω) q.
  const Rig rig = make_rig(kPoints);
  const Matrix s = rig.triaxial(std::vector<Index>{0, 1, 2});
  const ComplexMatrix f = line_loads(true);
  const ComplexMatrix y = test::synthesise(rig, s, kLines, f);
  const LoadSpectrum id = identify(kLines, receptance(rig.sys, s, rig.inputs, kLines), y);
  const ComplexMatrix q = s.cast<Complex>().completeOrthogonalDecomposition().solve(y);
  const ComplexMatrix dq = loads_from_motion(rig.sys, kLines, q);
  // B is the reduced body DOFs' identity up to ordering: compare DOF loads.
  EXPECT_LT(rel_err(dq, dof_loads(id, rig.inputs)), 1e-10);
  EXPECT_LT(rel_err(dq, rig.inputs.cast<Complex>() * f), 1e-10);
}

TEST(Identification, DofLoadsReproduceTheMeasuredResponse) {
  // The identified spectrum drives the harmonic solver directly and gives back Y.
  const Rig rig = make_rig(kPoints);
  const Matrix s = rig.triaxial(std::vector<Index>{0, 1, 2, 3});
  const ComplexMatrix y = test::synthesise(rig, s, kLines, line_loads(true));
  const LoadSpectrum id = identify(kLines, receptance(rig.sys, s, rig.inputs, kLines), y);
  const ComplexMatrix loads = dof_loads(id, rig.inputs);
  ASSERT_EQ(loads.rows(), rig.sys.n_dofs());
  solver::DirectHarmonicSolver direct(rig.sys);
  for (Index j = 0; j < id.n_lines(); ++j) {
    ComplexMatrix q;
    ASSERT_EQ(direct.solve(2 * std::numbers::pi * kLines[static_cast<std::size_t>(j)], 0, loads.col(j), q),
              solver::HarmonicStatus::success);
    EXPECT_LT(rel_err(s.cast<Complex>() * q, y.col(j)), 1e-10);
  }
}

TEST(Identification, ChannelWeightsDiscountACorruptedChannel) {
  const Rig rig = make_rig(kPoints);
  const Matrix s = rig.triaxial(std::vector<Index>{0, 1, 2, 3});
  const ComplexMatrix f = line_loads(false);
  ComplexMatrix y = test::synthesise(rig, s, kLines, f);
  y.row(4) *= 1.5;  // a channel with a 50 % calibration error
  const std::vector<ComplexMatrix> h = receptance(rig.sys, s, rig.inputs, kLines);
  IdentificationOptions opt;
  opt.method = Regularisation::none;
  const double plain = rel_err(identify(kLines, h, y, opt).inputs, f);
  opt.channel_weights = Vector::Ones(12);
  opt.channel_weights(4) = 1e-6;
  const double weighted = rel_err(identify(kLines, h, y, opt).inputs, f);
  EXPECT_GT(plain, 1e-2);
  EXPECT_LT(weighted, 1e-5);
}

TEST(Identification, InputScalesLeavePlainLeastSquaresUnchanged) {
  // Column scaling does not change the least-squares solution: f = S x must be undone right.
  const Rig rig = make_rig(kPoints);
  const Matrix s = rig.triaxial(std::vector<Index>{0, 1, 2, 3});
  const ComplexMatrix f = line_loads(true);
  const ComplexMatrix y0 = test::synthesise(rig, s, kLines, f);
  const ComplexMatrix y = y0 + test::complex_noise(12, y0.cols(), 1e-2 * y0.norm() / 12, 5);
  const std::vector<ComplexMatrix> h = receptance(rig.sys, s, rig.inputs, kLines);
  IdentificationOptions opt;
  opt.method = Regularisation::none;
  const ComplexMatrix plain = identify(kLines, h, y, opt).inputs;
  opt.input_scales = Vector::Ones(6);
  opt.input_scales.tail(3).setConstant(0.1);  // moments typically a tenth, in N·m
  EXPECT_LT(rel_err(identify(kLines, h, y, opt).inputs, plain), 1e-10);
  EXPECT_GT(rel_err(plain, f), 1e-4);  // the noise is there
  opt.method = Regularisation::gcv;
  EXPECT_LT(rel_err(identify(kLines, h, y0, opt).inputs, f), 1e-10);
}

TEST(Identification, SquareAboveTheConditionLimitTakesTheLCurve) {
  // Forcing the square route through the regulariser (limit 1): GCV is degenerate for m = n,
  // so the line must be solved exactly as with the L-curve, λ > 0, residual as reported.
  const Rig rig = make_rig({});
  const ComplexMatrix f = line_loads(true);
  const std::vector<ComplexMatrix> h = receptance(rig.sys, rig.reference(), rig.inputs, kLines);
  const ComplexMatrix y = test::synthesise(rig, rig.reference(), kLines, f);
  IdentificationOptions opt;
  opt.square_condition_limit = 1.0;
  const LoadSpectrum gcv = identify(kLines, h, y, opt);
  opt.method = Regularisation::l_curve;
  const LoadSpectrum lc = identify(kLines, h, y, opt);
  EXPECT_LT(rel_err(gcv.inputs, lc.inputs), 1e-14);
  for (Index j = 0; j < gcv.n_lines(); ++j) {
    const LineReport& r = gcv.lines[static_cast<std::size_t>(j)];
    EXPECT_EQ(r.solve, LineSolve::regularised);
    EXPECT_GT(r.lambda, 0.0);
    const double res = (h[static_cast<std::size_t>(j)] * gcv.inputs.col(j) - y.col(j)).norm();
    EXPECT_NEAR(r.residual_norm, res, 1e-9 * res);
    EXPECT_GT(res, 1e-6 * y.col(j).norm());  // regularised: no longer an exact fit
  }
}

std::string identify_message(const Matrix& s, const Rig& rig) {
  try {
    identify(kLines, receptance(rig.sys, s, rig.inputs, kLines),
             ComplexMatrix::Zero(s.rows(), static_cast<Index>(kLines.size())));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Identification, FewerChannelsThanInputsIsAnInputError) {
  const Rig rig = make_rig(kPoints);
  Matrix s(4, rig.sys.n_dofs());
  s << rig.triaxial(0), rig.uniaxial(1, 2);
  const std::string msg = identify_message(s, rig);
  EXPECT_THAT(msg, HasSubstr("4 channels for 6 unknown inputs"));
  EXPECT_THAT(msg, HasSubstr("rigid body: ≥ 6"));
}

TEST(Identification, TwoTriaxialSensorsGiveOnlyFiveIndependentChannels) {
  // Six channels, but rotation about the line through the two points is unobserved.
  const Rig rig = make_rig(kPoints);
  const std::string msg = identify_message(rig.triaxial(std::vector<Index>{0, 1}), rig);
  EXPECT_THAT(msg, HasSubstr("6 channels give only 5 independent responses for 6 unknown"));
  EXPECT_THAT(msg, HasSubstr("line 0 (6 Hz)"));
}

TEST(Identification, InconsistentSizesAreInputErrors) {
  const Rig rig = make_rig(kPoints);
  const Matrix s = rig.triaxial(std::vector<Index>{0, 1, 2});
  const std::vector<ComplexMatrix> h = receptance(rig.sys, s, rig.inputs, kLines);
  const ComplexMatrix y = ComplexMatrix::Zero(9, static_cast<Index>(kLines.size()));
  EXPECT_THROW(identify(kLines, h, y.topRows(8)), InputError);
  EXPECT_THROW(identify(kLines, h, y.leftCols(2)), InputError);
  IdentificationOptions opt;
  opt.channel_weights = Vector::Ones(8);
  EXPECT_THROW(identify(kLines, h, y, opt), InputError);
  EXPECT_THROW(receptance(rig.sys, s.leftCols(5), rig.inputs, kLines), InputError);
}

}  // namespace
}  // namespace tmdfe::inverse
