#pragma once
/// \file Numerical self-checks of solved results, reported beside them (issue 18): how well
/// modes are M-orthonormal, and the backward error of harmonic solutions.
#include <vector>

#include "common/types.h"
#include "solver/harmonic_driver.h"

namespace tmdfe::solver {

/// Modes whose M-orthonormality error exceeds this are reported with a warning.
inline constexpr double kOrthogonalityTolerance = 1e-8;
/// A harmonic solution whose backward error exceeds this is reported with a warning (a
/// backward-stable direct solve gives ~1e-16 times a modest growth factor).
inline constexpr double kBackwardErrorTolerance = 1e-10;

/// max over i, j of |φᵢᵀ M φⱼ − δᵢⱼ| for the columns φ of `modes` (0 without modes).
double mass_orthogonality_error(const Matrix& modes, const SparseMatrix& M);

/// Normwise backward error of q as a solution of D q = f:
/// \f$ \eta = \|Dq - f\|_\infty / (\|D\|_\infty \|q\|_\infty + \|f\|_\infty) \f$
/// (Rigal & Gaches 1967; Higham, Accuracy and Stability of Numerical Algorithms, Thm 7.1):
/// the smallest relative change of D and f for which q is exact. 0 when q = f = 0.
double backward_error(const ComplexSparse& D, const Eigen::VectorXcd& q, const Eigen::VectorXcd& f);

struct BackwardError {
  double frequency_hz = 0;
  double value = 0;  ///< backward_error of the solution by the driver's method
};

/// The backward errors of the driver's method (direct or modal, as chosen) at each of
/// `frequencies_hz`: q from a sweep of those frequencies, D(ω, Ω) assembled afresh. The
/// modal method's value includes its truncation error. Throws NumericalError on a failed solve.
std::vector<BackwardError> harmonic_backward_errors(HarmonicDriver& driver,
                                                    const DynamicSystem& sys, double spin,
                                                    const HarmonicLoadFunction& F,
                                                    const std::vector<double>& frequencies_hz);

}  // namespace tmdfe::solver
