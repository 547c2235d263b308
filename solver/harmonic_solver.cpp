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
    : basis_(modes), lambda_(eigenvalues) {
  check_sizes(sys);
  const Index n = sys.K.rows();
  const Index m = static_cast<Index>(eigenvalues.size());
  TMDFE_ASSERT(modes.rows() == n && modes.cols() == m && m > 0);
  const Vector& zeta = options.modal_damping_ratios;
  TMDFE_ASSERT(zeta.size() == 0 || zeta.size() == m);
  const Matrix& shapes = options.load_shapes;
  const bool want_augmentation = shapes.size() > 0;
  TMDFE_ASSERT(!want_augmentation || shapes.rows() == n);

  // K⁻¹ for the truncated part (residual flexibility or augmentation vectors).
  std::string k_problem;
  if (!want_augmentation && !options.static_correction) {
    correction_message_ = "static correction disabled by option";
  } else if (!want_augmentation && m == n) {
    // K⁻¹ − ΦΛ⁻¹Φᵀ = 0 for a complete basis; computing it would only add cancellation error.
    correction_message_ = "static correction not needed: all modes kept";
  } else if (lambda_.minCoeff() <= 1e-12 * lambda_.cwiseAbs().maxCoeff()) {
    k_problem = "a kept mode has λ ≈ 0 (rigid-body mode; K is singular)";
  } else {
    k_factor_ = std::make_unique<CholmodSolver>(FactorKind::supernodal_llt);
    k_factor_->analyze_pattern(sys.K);
    if (k_factor_->factorize(sys.K) != FactorStatus::success) {
      k_problem = "K is not positive definite (CHOLMOD fails at column " +
                  std::to_string(k_factor_->failed_column()) + "; free structure or mechanism)";
      k_factor_.reset();
    }
  }

  if (want_augmentation && k_factor_) {
    augmented_ = true;
    correction_message_ = "static correction not needed: contained in the augmented basis";
    const Matrix r = augmentation_vectors(sys.M, shapes);
    const Index p = static_cast<Index>(r.cols());
    if (p < shapes.cols()) {
      augmentation_message_ = std::to_string(shapes.cols() - p) + " of " +
                              std::to_string(shapes.cols()) +
                              " load shapes dropped: already in span(Φ, earlier shapes)";
    }
    basis_.conservativeResize(n, m + p);
    basis_.rightCols(p) = r;
    k_factor_.reset();  // no longer needed: the static part lives in the basis
  } else if (want_augmentation) {
    augmentation_message_ =
        "modal truncation augmentation off: " + k_problem + "; plain modal truncation";
    correction_message_ = "static correction off: " + k_problem;
  } else if (k_factor_) {
    correction_active_ = true;
  } else if (!k_problem.empty()) {
    correction_message_ = "static correction off: " + k_problem;
  }

  // Projections VᵀAV (dense r × r). Plain truncation takes ΦᵀKΦ = Λ. With augmentation the
  // whole VᵀKV is projected, Φ block included: the static response is exact only if the
  // Galerkin matrix is consistent with V, and ΦᵀKΦ of computed modes departs from Λ by
  // ~ε·κ(K) (measured on the 30-element beam: 1e-9 static error with Λ, 3e-11 projected).
  const Index nb = n_basis();
  const auto project = [this](const SparseMatrix& a) -> Matrix {
    const Matrix a_v = a * basis_;
    return basis_.transpose() * a_v;
  };
  if (augmented_) {
    k_r_ = project(sys.K);
  } else {
    k_r_ = lambda_.asDiagonal();
  }
  c_r_ = present(sys.C) ? project(sys.C) : Matrix::Zero(nb, nb);
  for (Index i = 0; i < zeta.size(); ++i) {
    c_r_(i, i) += 2.0 * zeta[i] * std::sqrt(std::max(lambda_[i], 0.0));
  }
  has_kh_ = present(sys.Kh);
  has_g_ = present(sys.G);
  if (has_kh_) kh_r_ = project(sys.Kh);
  if (has_g_) g_r_ = project(sys.G);
  d_r_.resize(nb, nb);
}

Matrix ModalHarmonicSolver::augmentation_vectors(const SparseMatrix& M,
                                                 const Matrix& shapes) const {
  // Dickens et al. 1997: static residuals R = K⁻¹S − ΦΛ⁻¹ΦᵀS.
  const Index m = n_modes();
  const Matrix phi = basis_.leftCols(m);
  const Matrix u = k_factor_->solve(shapes);
  const Matrix phi_t_s = phi.transpose() * shapes;
  const Matrix r = u - phi * (lambda_.cwiseInverse().asDiagonal() * phi_t_s);

  // Classical Gram–Schmidt twice in the M inner product against [Φ, kept columns]. A column
  // is dependent when what is left is below drop_tol of its static response ‖K⁻¹sⱼ‖_M:
  // leaving it out then changes no static response in span(S) by more than that.
  constexpr double drop_tol = 1e-10;
  Matrix q(r.rows(), r.cols());
  Index p = 0;
  for (Index j = 0; j < r.cols(); ++j) {
    const double reference = std::sqrt(std::max(u.col(j).dot(M * u.col(j)), 0.0));
    Vector v = r.col(j);
    for (int pass = 0; pass < 2; ++pass) {
      const Vector mv = M * v;
      v -= phi * (phi.transpose() * mv);
      v -= q.leftCols(p) * (q.leftCols(p).transpose() * mv);
    }
    const double norm = std::sqrt(std::max(v.dot(M * v), 0.0));
    if (!(norm > drop_tol * reference)) continue;
    q.col(p++) = v / norm;
  }
  return q.leftCols(p);
}

ModalHarmonicSolver::~ModalHarmonicSolver() = default;

HarmonicStatus ModalHarmonicSolver::solve(double omega, double spin, const ComplexMatrix& F,
                                          ComplexMatrix& Q) {
  TMDFE_ASSERT(F.rows() == n_dofs());

  // D_r = VᵀKV − ω²I + i·Vᵀ K_h V + iω(Vᵀ C V + diag(2ζω) + Ω·Vᵀ G V)
  const Complex iw(0.0, omega);
  d_r_ = k_r_.cast<Complex>() + iw * c_r_.cast<Complex>();
  if (has_g_ && spin != 0.0) d_r_ += (iw * spin) * g_r_.cast<Complex>();
  if (has_kh_) d_r_ += Complex(0.0, 1.0) * kh_r_.cast<Complex>();
  d_r_.diagonal().array() -= omega * omega;

  // f_r = Vᵀ F
  ComplexMatrix f_r(n_basis(), F.cols());
  f_r.real() = basis_.transpose() * F.real();
  f_r.imag() = basis_.transpose() * F.imag();

  const Eigen::PartialPivLU<ComplexMatrix> lu(d_r_);
  if (!(lu.rcond() > std::numeric_limits<double>::epsilon())) return HarmonicStatus::singular;
  const ComplexMatrix y = lu.solve(f_r);

  Q.resize(F.rows(), F.cols());
  Q.real() = basis_ * y.real();
  Q.imag() = basis_ * y.imag();

  if (correction_active_) {
    // Residual flexibility (K⁻¹ − Φ Λ⁻¹ Φᵀ) F does not depend on ω: cached for a fixed F.
    // Without augmentation the basis is Φ alone.
    if (cached_f_.rows() != F.rows() || cached_f_.cols() != F.cols() || cached_f_ != F) {
      cached_correction_.resize(F.rows(), F.cols());
      const Matrix lambda_inv_fr_re = lambda_.cwiseInverse().asDiagonal() * f_r.real();
      const Matrix lambda_inv_fr_im = lambda_.cwiseInverse().asDiagonal() * f_r.imag();
      cached_correction_.real() = k_factor_->solve(Matrix(F.real())) - basis_ * lambda_inv_fr_re;
      cached_correction_.imag() = k_factor_->solve(Matrix(F.imag())) - basis_ * lambda_inv_fr_im;
      cached_f_ = F;
    }
    Q += cached_correction_;
  }
  if (!Q.allFinite()) return HarmonicStatus::failed;
  return HarmonicStatus::success;
}

}  // namespace tmdfe::solver
