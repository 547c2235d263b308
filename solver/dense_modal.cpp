#include "solver/dense_modal.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "solver/cholmod_solver.h"

namespace tmdfe::solver {

namespace {

/// Median of K_ii / M_ii over DOFs with both positive: the eigenvalue scale of the model.
double eigenvalue_scale(const SparseMatrix& K, const SparseMatrix& M) {
  std::vector<double> r;
  for (Index i = 0; i < K.rows(); ++i) {
    const double k = K.coeff(i, i), m = M.coeff(i, i);
    if (k > 0 && m > 0) r.push_back(k / m);
  }
  if (r.empty()) return 1.0;
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return r[r.size() / 2];
}

/// CHOLMOD's LLᵀ of A = K − σM, which names the failing DOF of a mechanism (neither stiffness
/// nor mass); false, with `res` saying so, when A is not positive definite.
bool check_positive_definite(const SparseMatrix& A, ModalResult& res) {
  CholmodSolver chol(FactorKind::supernodal_llt);
  chol.analyze_pattern(A);
  res.n_factorizations = 1;
  if (chol.factorize(A) == FactorStatus::success) return true;
  res.status = ModalStatus::factorization_failed;
  res.failed_dof = chol.failed_column();
  res.message = "K - sigma*M is not positive definite at DOF " + std::to_string(res.failed_dof) +
                " (no stiffness and no mass there)";
  return false;
}

/// The modes φ = L⁻ᵀ y of the picked eigenvectors y (columns of Y), mass-normalised with the
/// largest entry positive, their eigenvalues, frequencies and residuals, into `res`.
void fill_modes(ModalResult& res, const Matrix& L, const Matrix& Y, const std::vector<Index>& pick,
                const SparseMatrix& K, const SparseMatrix& M, double sigma) {
  const Index n = K.rows();
  const Index m = static_cast<Index>(pick.size());
  res.eigenvalues.resize(m);
  res.modes.resize(n, m);
  res.frequencies_hz.resize(m);
  res.relative_residuals.resize(m);
  for (Index j = 0; j < m; ++j) {
    Vector phi = L.transpose().triangularView<Eigen::Upper>().solve(Y.col(pick[j]));
    phi /= std::sqrt(phi.dot(M * phi));
    // The Rayleigh quotient φᵀKφ (φᵀMφ = 1), not σ + 1/θ: the latter loses the digits of λ
    // that 1/θ shares with σ when |σ| ≪ λ (a light bar under a heavy tip: 2e-5 relative).
    const double lambda = phi.dot(K * phi);
    Index big = 0;
    phi.cwiseAbs().maxCoeff(&big);
    if (phi(big) < 0) phi = -phi;
    res.eigenvalues(j) = lambda;
    res.modes.col(j) = phi;
    res.frequencies_hz(j) = std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2 * std::numbers::pi);
    const Vector kphi = K * phi, mphi = M * phi;
    const double scale = std::max(kphi.norm(), std::abs(sigma) * mphi.norm());
    res.relative_residuals(j) = (kphi - lambda * mphi).norm() / scale;
  }
}

}  // namespace

ModalResult solve_modes_dense(const SparseMatrix& K, const SparseMatrix& M,
                              const ModalOptions& opts) {
  ModalResult res;
  res.method = "dense (Eigen SelfAdjointEigenSolver of L^-1 M L^-T, K - sigma*M = L L^T)";
  const Index n = K.rows();
  // σ well below the spectrum but not so far that the elastic modes lose digits:
  // relative accuracy of mode i ≈ ε (λᵢ − σ)/(λ₁ − σ).
  const double sigma = -1e-3 * eigenvalue_scale(K, M);
  res.shift_used = sigma;
  const SparseMatrix A = K - sigma * M;
  if (!check_positive_definite(A, res)) return res;
  const Eigen::LLT<Matrix> llt{Matrix(A)};
  Matrix C = llt.matrixL().solve(Matrix(M));
  C = llt.matrixL().solve(Matrix(C.transpose()));  // L⁻¹ M L⁻ᵀ (M symmetric)
  const Eigen::SelfAdjointEigenSolver<Matrix> es(0.5 * (C + C.transpose()));
  if (es.info() != Eigen::Success) {
    res.status = ModalStatus::not_converged;
    res.message = "dense symmetric eigensolver failed";
    return res;
  }
  const double theta_max = es.eigenvalues().cwiseAbs().maxCoeff();
  // θ descending ⇔ λ ascending; θ ≤ 0 at rounding level = infinite eigenvalue (massless)
  std::vector<Index> finite;
  for (Index i = n - 1; i >= 0; --i) {
    if (es.eigenvalues()(i) > 1e-13 * theta_max) finite.push_back(i);
  }
  std::vector<Index> pick;
  const bool band = opts.band_hz_max > 0;
  // A band from 0 Hz includes the rigid-body modes, whose λ come out at rounding level on
  // either side of zero.
  const double lo = opts.band_hz_min > 0 ? std::pow(2 * std::numbers::pi * opts.band_hz_min, 2)
                                         : -std::numeric_limits<double>::infinity();
  const double hi = std::pow(2 * std::numbers::pi * opts.band_hz_max, 2);
  for (Index i : finite) {
    const double lambda = sigma + 1.0 / es.eigenvalues()(i);
    if (band ? (lambda >= lo && lambda <= hi) : static_cast<int>(pick.size()) < opts.n_modes) {
      pick.push_back(i);
    }
  }
  fill_modes(res, llt.matrixL(), es.eigenvectors(), pick, K, M, sigma);
  const Index m = static_cast<Index>(pick.size());
  // The whole finite spectrum is known: the count below the check shift is exact.
  res.sturm_shift = band ? hi : (m > 0 ? res.eigenvalues(m - 1) : sigma);
  res.sturm_count = m;
  res.sturm_expected = m;
  if (!band && opts.n_modes > m) {
    std::ostringstream msg;
    msg << "model has only " << m << " finite modes; " << opts.n_modes << " asked";
    res.message = msg.str();
  }
  return res;
}

}  // namespace tmdfe::solver
