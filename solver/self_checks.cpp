#include "solver/self_checks.h"

#include <cmath>
#include <numbers>
#include <string>

#include "common/error.h"

namespace tmdfe::solver {

double mass_orthogonality_error(const Matrix& modes, const SparseMatrix& M) {
  if (modes.cols() == 0) return 0.0;
  const Matrix g = modes.transpose() * (M * modes);
  return (g - Matrix::Identity(g.rows(), g.cols())).cwiseAbs().maxCoeff();
}

double backward_error(const ComplexSparse& D, const Eigen::VectorXcd& q,
                      const Eigen::VectorXcd& f) {
  // ‖D‖∞: the largest absolute row sum.
  Vector row_sums = Vector::Zero(D.rows());
  for (Index k = 0; k < D.outerSize(); ++k) {
    for (ComplexSparse::InnerIterator it(D, k); it; ++it) row_sums[it.row()] += std::abs(it.value());
  }
  const double d_norm = D.rows() > 0 ? row_sums.maxCoeff() : 0.0;
  const double denominator =
      d_norm * q.cwiseAbs().maxCoeff() + (f.size() > 0 ? f.cwiseAbs().maxCoeff() : 0.0);
  if (denominator == 0.0) return 0.0;
  return (D * q - f).cwiseAbs().maxCoeff() / denominator;
}

std::vector<BackwardError> harmonic_backward_errors(HarmonicDriver& driver,
                                                    const DynamicSystem& sys, double spin,
                                                    const HarmonicLoadFunction& F,
                                                    const std::vector<double>& frequencies_hz) {
  const Index n = sys.n_dofs();
  SparseMatrix identity(n, n);
  identity.setIdentity();
  ComplexMatrix Q;
  if (driver.sweep(frequencies_hz, identity, F, Q) != HarmonicStatus::success) {
    throw NumericalError("harmonic self-check: the solve at " + std::to_string(driver.failed_hz()) +
                         " Hz failed");
  }
  std::vector<BackwardError> out;
  for (std::size_t k = 0; k < frequencies_hz.size(); ++k) {
    const double omega = 2.0 * std::numbers::pi * frequencies_hz[k];
    const ComplexSparse D = dynamic_stiffness(sys, omega, spin);
    out.push_back({frequencies_hz[k], backward_error(D, Q.col(static_cast<Index>(k)), F(omega))});
  }
  return out;
}

}  // namespace tmdfe::solver
