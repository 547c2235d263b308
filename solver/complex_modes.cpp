#include "solver/complex_modes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"

namespace tmdfe::solver {

namespace {

bool present(const SparseMatrix& a) { return a.rows() > 0 && a.cols() > 0; }

Matrix project(const SparseMatrix& a, const Matrix& phi) {
  const Matrix a_phi = a * phi;
  return phi.transpose() * a_phi;
}

/// Reduced matrices, projected once and reused over spin speeds.
struct Reduced {
  ComplexMatrix k;  ///< Λ + i·ΦᵀK_hΦ
  Matrix c;         ///< ΦᵀCΦ + diag(2ζω)
  Matrix g;         ///< ΦᵀGΦ (empty when G absent)
  Vector w;         ///< balancing scale √λᵢ (floored)
};

Reduced reduce(const DynamicSystem& sys, const Matrix& phi, const Vector& lambda,
               const Vector& zeta) {
  const Index n = sys.K.rows();
  const Index m = static_cast<Index>(lambda.size());
  TMDFE_ASSERT(phi.rows() == n && phi.cols() == m && m > 0);
  TMDFE_ASSERT(zeta.size() == 0 || zeta.size() == m);
  Reduced r;
  r.k = lambda.cast<Complex>().asDiagonal();
  if (present(sys.Kh)) r.k += Complex(0.0, 1.0) * project(sys.Kh, phi).cast<Complex>();
  r.c = present(sys.C) ? project(sys.C, phi) : Matrix::Zero(m, m);
  for (Index i = 0; i < zeta.size(); ++i) {
    r.c(i, i) += 2.0 * zeta[i] * std::sqrt(std::max(lambda[i], 0.0));
  }
  if (present(sys.G)) r.g = project(sys.G, phi);
  const double lambda_max = lambda.cwiseAbs().maxCoeff();
  const double floor = lambda_max > 0.0 ? 1e-12 * lambda_max : 1.0;
  r.w = lambda.cwiseMax(floor).cwiseSqrt();
  return r;
}

std::vector<ComplexMode> modes_at(const Reduced& r, const Matrix& phi, double spin,
                                  const WhirlOptions* whirl) {
  const Index m = r.k.rows();
  // z = [W y; ẏ] (a similarity transform of [y; ẏ], W = diag(√λ)):
  // ż = [[0, W], [−K_r W⁻¹, −D_r]] z, D_r = C_r + Ω G_r.
  ComplexMatrix a = ComplexMatrix::Zero(2 * m, 2 * m);
  a.topRightCorner(m, m) = r.w.cast<Complex>().asDiagonal();
  a.bottomLeftCorner(m, m) = -r.k * r.w.cwiseInverse().cast<Complex>().asDiagonal();
  a.bottomRightCorner(m, m) = -r.c.cast<Complex>();
  const bool gyro = r.g.size() > 0 && spin != 0.0;
  if (gyro) a.bottomRightCorner(m, m) -= spin * r.g.cast<Complex>();

  Eigen::ComplexEigenSolver<ComplexMatrix> es(a, /*computeEigenvectors=*/true);
  if (es.info() != Eigen::Success) {
    throw NumericalError("complex_modes: the state-space eigensolver did not converge");
  }
  const ComplexVector& s_all = es.eigenvalues();
  const double s_scale = s_all.cwiseAbs().maxCoeff();
  const double real_tol = 1e-9 * std::max(s_scale, 1e-300);

  const bool judge_whirl = whirl != nullptr && gyro;
  if (judge_whirl) {
    TMDFE_ASSERT(whirl->dof_a >= 0 && whirl->dof_a < phi.rows());
    TMDFE_ASSERT(whirl->dof_b >= 0 && whirl->dof_b < phi.rows());
  }

  std::vector<ComplexMode> out;
  out.reserve(static_cast<size_t>(m));
  for (Index k = 0; k < 2 * m; ++k) {
    const Complex s = s_all[k];
    const bool is_real = std::abs(s.imag()) <= real_tol;
    if (!is_real && s.imag() < 0.0) continue;  // the conjugate partner
    ComplexMode mode;
    mode.s = s;
    mode.frequency_hz = is_real ? 0.0 : s.imag() / (2.0 * std::numbers::pi);
    mode.undamped_frequency_hz = std::abs(s) / (2.0 * std::numbers::pi);
    mode.damping_ratio = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 0.0;
    mode.modal_coordinates =
        r.w.cwiseInverse().cast<Complex>().asDiagonal() * es.eigenvectors().col(k).head(m);
    mode.modal_coordinates.normalize();
    mode.whirl = 0;
    if (judge_whirl && !is_real) {
      // Time average of q_a q̇_b − q_b q̇_a for q = Re(x e^{st}) is ∝ Im(s)·Im(x_a x̄_b):
      // positive when (q_a, q_b) turns from a towards b, i.e. positively about the spin axis.
      const Complex xa =
          phi.row(whirl->dof_a).dot(mode.modal_coordinates.real()) +
          Complex(0.0, 1.0) * phi.row(whirl->dof_a).dot(mode.modal_coordinates.imag());
      const Complex xb =
          phi.row(whirl->dof_b).dot(mode.modal_coordinates.real()) +
          Complex(0.0, 1.0) * phi.row(whirl->dof_b).dot(mode.modal_coordinates.imag());
      const double sense = (xa * std::conj(xb)).imag();
      const double size = 0.5 * (std::norm(xa) + std::norm(xb));
      if (size > 0.0 && std::abs(sense) > whirl->tolerance * size) {
        mode.whirl = (sense > 0.0) == (spin > 0.0) ? +1 : -1;
      }
    }
    out.push_back(std::move(mode));
  }
  std::sort(out.begin(), out.end(), [](const ComplexMode& x, const ComplexMode& y) {
    if (x.frequency_hz != y.frequency_hz) return x.frequency_hz < y.frequency_hz;
    return std::abs(x.s) < std::abs(y.s);
  });
  return out;
}

}  // namespace

std::vector<ComplexMode> complex_modes(const DynamicSystem& sys, const Matrix& modes,
                                       const Vector& eigenvalues, double spin,
                                       const WhirlOptions* whirl,
                                       const Vector& modal_damping_ratios) {
  const Reduced r = reduce(sys, modes, eigenvalues, modal_damping_ratios);
  return modes_at(r, modes, spin, whirl);
}

CampbellTable campbell_table(const DynamicSystem& sys, const Matrix& modes,
                             const Vector& eigenvalues, const std::vector<double>& spins,
                             const WhirlOptions* whirl, const Vector& modal_damping_ratios) {
  const Reduced r = reduce(sys, modes, eigenvalues, modal_damping_ratios);
  CampbellTable table;
  table.spins = spins;
  table.modes.reserve(spins.size());
  for (const double spin : spins) table.modes.push_back(modes_at(r, modes, spin, whirl));
  return table;
}

}  // namespace tmdfe::solver
