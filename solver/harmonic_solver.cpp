#include "solver/harmonic_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/error.h"
#include "solver/cholmod_solver.h"

namespace tmdfe::solver {

namespace {

bool present(const SparseMatrix& a) { return a.rows() > 0 && a.cols() > 0; }

void check_sizes(const DynamicSystem& sys) {
  const Index n = sys.K.rows();
  TMDFE_ASSERT(sys.K.cols() == n && sys.M.rows() == n && sys.M.cols() == n);
  for (const SparseMatrix* a : {&sys.C, &sys.Kh, &sys.G}) {
    TMDFE_ASSERT(!present(*a) || (a->rows() == n && a->cols() == n));
  }
}

/// Coefficients of D = K + i·Kh − ω²·M + iω·C + iωΩ·G.
struct Coefficients {
  Complex k, kh, m, c, g;
  Coefficients(double omega, double spin)
      : k(1.0), kh(0.0, 1.0), m(-omega * omega), c(0.0, omega), g(0.0, omega * spin) {}
};

}  // namespace

ComplexSparse dynamic_stiffness(const DynamicSystem& sys, double omega, double spin) {
  check_sizes(sys);
  const Coefficients co(omega, spin);
  ComplexSparse d = sys.K.cast<Complex>() * co.k + sys.M.cast<Complex>() * co.m;
  if (present(sys.Kh)) d += sys.Kh.cast<Complex>() * co.kh;
  if (present(sys.C)) d += sys.C.cast<Complex>() * co.c;
  if (present(sys.G)) d += sys.G.cast<Complex>() * co.g;
  return d;
}

// ---------------------------------------------------------------------------------------------

DirectHarmonicSolver::DirectHarmonicSolver(const DynamicSystem& sys) {
  check_sizes(sys);
  const Index n = sys.K.rows();
  const SparseMatrix* all[] = {&sys.K, &sys.M, &sys.C, &sys.Kh, &sys.G};

  // Union pattern, diagonal always present (explicit zeros kept: setFromTriplets does not
  // prune), so that any later refill fits.
  std::vector<Eigen::Triplet<Complex, Index>> t;
  Index nnz = n;
  for (const SparseMatrix* a : all) nnz += present(*a) ? a->nonZeros() : 0;
  t.reserve(static_cast<size_t>(nnz));
  for (Index j = 0; j < n; ++j) t.emplace_back(j, j, 0.0);
  for (const SparseMatrix* a : all) {
    if (!present(*a)) continue;
    for (Index j = 0; j < a->outerSize(); ++j) {
      for (SparseMatrix::InnerIterator it(*a, j); it; ++it) t.emplace_back(it.row(), j, 0.0);
    }
  }
  d_.resize(n, n);
  d_.setFromTriplets(t.begin(), t.end());
  d_.makeCompressed();

  const auto build = [this](const SparseMatrix& a, Scatter& s) {
    if (!present(a)) return;
    s.pos.reserve(static_cast<size_t>(a.nonZeros()));
    s.value.reserve(static_cast<size_t>(a.nonZeros()));
    const Index* outer = d_.outerIndexPtr();
    const Index* inner = d_.innerIndexPtr();
    for (Index j = 0; j < a.outerSize(); ++j) {
      for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
        const Index* p = std::lower_bound(inner + outer[j], inner + outer[j + 1], it.row());
        s.pos.push_back(static_cast<Index>(p - inner));
        s.value.push_back(it.value());
      }
    }
  };
  build(sys.K, k_);
  build(sys.M, m_);
  build(sys.C, c_);
  build(sys.Kh, kh_);
  build(sys.G, g_);
}

DirectHarmonicSolver::~DirectHarmonicSolver() = default;

void DirectHarmonicSolver::refill(double omega, double spin) {
  const Coefficients co(omega, spin);
  Complex* x = d_.valuePtr();
  std::fill_n(x, d_.nonZeros(), Complex(0.0));
  const auto add = [x](const Scatter& s, Complex coefficient) {
    for (size_t k = 0; k < s.pos.size(); ++k) x[s.pos[k]] += coefficient * s.value[k];
  };
  add(k_, co.k);
  add(m_, co.m);
  add(c_, co.c);
  add(kh_, co.kh);
  add(g_, co.g);
}

HarmonicStatus DirectHarmonicSolver::solve(double omega, double spin, const ComplexMatrix& F,
                                           ComplexMatrix& Q) {
  TMDFE_ASSERT(F.rows() == n_dofs());
  refill(omega, spin);
  if (!analysed_) {
    if (lu_.analyze_pattern(d_) != HarmonicStatus::success) return HarmonicStatus::failed;
    analysed_ = true;
  }
  const HarmonicStatus status = lu_.factorize(d_);
  if (status != HarmonicStatus::success) return status;
  Q.resize(F.rows(), F.cols());
  for (Index j = 0; j < F.cols(); ++j) lu_.solve_in_place(F.col(j).data(), Q.col(j).data());
  return HarmonicStatus::success;
}

// ---------------------------------------------------------------------------------------------

ModalHarmonicSolver::ModalHarmonicSolver(const DynamicSystem& sys, const Matrix& modes,
                                         const Vector& eigenvalues,
                                         const ModalHarmonicOptions& options)
    : phi_(modes), lambda_(eigenvalues) {
  check_sizes(sys);
  const Index n = sys.K.rows();
  const Index m = static_cast<Index>(eigenvalues.size());
  TMDFE_ASSERT(modes.rows() == n && modes.cols() == m && m > 0);
  const Vector& zeta = options.modal_damping_ratios;
  TMDFE_ASSERT(zeta.size() == 0 || zeta.size() == m);

  // Projections ΦᵀAΦ (dense m × m).
  const auto project = [this](const SparseMatrix& a) -> Matrix {
    const Matrix a_phi = a * phi_;
    return phi_.transpose() * a_phi;
  };
  c_r_ = present(sys.C) ? project(sys.C) : Matrix::Zero(m, m);
  for (Index i = 0; i < zeta.size(); ++i) {
    c_r_(i, i) += 2.0 * zeta[i] * std::sqrt(std::max(lambda_[i], 0.0));
  }
  has_kh_ = present(sys.Kh);
  has_g_ = present(sys.G);
  if (has_kh_) kh_r_ = project(sys.Kh);
  if (has_g_) g_r_ = project(sys.G);
  d_r_.resize(m, m);

  if (!options.static_correction) {
    correction_message_ = "static correction disabled by option";
    return;
  }
  if (m == n) {
    // K⁻¹ − ΦΛ⁻¹Φᵀ = 0 for a complete basis; computing it would only add cancellation error.
    correction_message_ = "static correction not needed: all modes kept";
    return;
  }
  const double lambda_max = lambda_.cwiseAbs().maxCoeff();
  if (lambda_.minCoeff() <= 1e-12 * lambda_max) {
    correction_message_ =
        "static correction off: a kept mode has λ ≈ 0 (rigid-body mode; K is singular)";
    return;
  }
  k_factor_ = std::make_unique<CholmodSolver>(FactorKind::supernodal_llt);
  k_factor_->analyze_pattern(sys.K);
  const FactorStatus fs = k_factor_->factorize(sys.K);
  if (fs != FactorStatus::success) {
    correction_message_ =
        "static correction off: K is not positive definite (CHOLMOD fails at "
        "column " +
        std::to_string(k_factor_->failed_column()) + "; free structure or mechanism)";
    k_factor_.reset();
    return;
  }
  correction_active_ = true;
}

ModalHarmonicSolver::~ModalHarmonicSolver() = default;

HarmonicStatus ModalHarmonicSolver::solve(double omega, double spin, const ComplexMatrix& F,
                                          ComplexMatrix& Q) {
  TMDFE_ASSERT(F.rows() == n_dofs());
  const Index m = n_modes();

  // D_r = Λ − ω²I + i·Φᵀ K_h Φ + iω(Φᵀ C Φ + diag(2ζω) + Ω·Φᵀ G Φ)
  const Complex iw(0.0, omega);
  d_r_ = iw * c_r_.cast<Complex>();
  if (has_g_ && spin != 0.0) d_r_ += (iw * spin) * g_r_.cast<Complex>();
  if (has_kh_) d_r_ += Complex(0.0, 1.0) * kh_r_.cast<Complex>();
  d_r_.diagonal().array() += (lambda_.array() - omega * omega).cast<Complex>();

  // f_r = Φᵀ F
  ComplexMatrix f_r(m, F.cols());
  f_r.real() = phi_.transpose() * F.real();
  f_r.imag() = phi_.transpose() * F.imag();

  const Eigen::PartialPivLU<ComplexMatrix> lu(d_r_);
  if (!(lu.rcond() > std::numeric_limits<double>::epsilon())) return HarmonicStatus::singular;
  const ComplexMatrix y = lu.solve(f_r);

  Q.resize(F.rows(), F.cols());
  Q.real() = phi_ * y.real();
  Q.imag() = phi_ * y.imag();

  if (correction_active_) {
    // Residual flexibility (K⁻¹ − Φ Λ⁻¹ Φᵀ) F does not depend on ω: cached for a fixed F.
    if (cached_f_.rows() != F.rows() || cached_f_.cols() != F.cols() || cached_f_ != F) {
      cached_correction_.resize(F.rows(), F.cols());
      const Matrix lambda_inv_fr_re = lambda_.cwiseInverse().asDiagonal() * f_r.real();
      const Matrix lambda_inv_fr_im = lambda_.cwiseInverse().asDiagonal() * f_r.imag();
      cached_correction_.real() = k_factor_->solve(Matrix(F.real())) - phi_ * lambda_inv_fr_re;
      cached_correction_.imag() = k_factor_->solve(Matrix(F.imag())) - phi_ * lambda_inv_fr_im;
      cached_f_ = F;
    }
    Q += cached_correction_;
  }
  if (!Q.allFinite()) return HarmonicStatus::failed;
  return HarmonicStatus::success;
}

}  // namespace tmdfe::solver
