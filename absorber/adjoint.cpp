#include "absorber/adjoint.h"

#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <vector>
#include <numbers>

#include "common/error.h"

// LAPACK (Fortran interface; no LAPACKE on this platform).
extern "C" {
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv,
             int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a,
             const int* lda, const int* ipiv, std::complex<double>* b, const int* ldb, int* info);
}

namespace tmdfe::absorber {

namespace {

bool present(const SparseMatrix& a) { return a.rows() > 0 && a.cols() > 0 && a.nonZeros() > 0; }

/// v = ∂D q for ∂D = dK + i dKh − ω² dM + iω(dC + Ω dG).
ComplexVector apply_derivative(const solver::DynamicSystem& d, double omega, double spin,
                               const ComplexVector& q) {
  const Index n = static_cast<Index>(q.size());
  ComplexVector v = ComplexVector::Zero(n);
  const auto add = [&](const SparseMatrix& a, Complex s) {
    if (!present(a)) return;
    for (Index j = 0; j < a.outerSize(); ++j) {
      for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
        v[it.row()] += s * it.value() * q[j];
      }
    }
  };
  add(d.K, 1.0);
  add(d.Kh, Complex(0.0, 1.0));
  add(d.M, -omega * omega);
  add(d.C, Complex(0.0, omega));
  add(d.G, Complex(0.0, omega * spin));
  return v;
}

solver::DynamicSystem transposed(const solver::DynamicSystem& s) {
  solver::DynamicSystem t;
  t.K = s.K.transpose();
  t.M = s.M.transpose();
  if (s.C.rows() > 0) t.C = s.C.transpose();
  if (s.Kh.rows() > 0) t.Kh = s.Kh.transpose();
  if (s.G.rows() > 0) t.G = s.G.transpose();
  return t;
}

[[noreturn]] void singular_at(double omega, const char* how) {
  throw NumericalError("harmonic design response: D(ω) is singular at " +
                       std::to_string(omega / (2 * std::numbers::pi)) + " Hz (" + how +
                       "); an undamped resonance on the frequency grid? Add damping or move "
                       "the grid point");
}

/// Dense LU of D(ω) by LAPACK (zgetrf/zgetrs of the system's BLAS, OpenBLAS on Debian):
/// several times Eigen's own complex LU at the few hundred DOF of a reduced design model.
class DenseLu {
 public:
  explicit DenseLu(const solver::DynamicSystem& sys) : n_(static_cast<int>(sys.n_dofs())) {
    const auto dense = [](const SparseMatrix& a) { return present(a) ? Matrix(a) : Matrix(); };
    K_ = Matrix(sys.K);
    M_ = Matrix(sys.M);
    C_ = dense(sys.C);
    Kh_ = dense(sys.Kh);
    G_ = dense(sys.G);
    piv_.resize(static_cast<std::size_t>(n_));
  }
  /// Factorises D = K + iK_h − ω²M + iω(C + ΩG); false when (numerically) singular.
  bool factorise(double omega, double spin) {
    lu_.resize(n_, n_);
    Matrix im = Matrix::Zero(n_, n_);
    if (Kh_.size()) im += Kh_;
    if (C_.size()) im += omega * C_;
    if (G_.size()) im += (omega * spin) * G_;
    lu_.real() = K_ - (omega * omega) * M_;
    lu_.imag() = im;
    int info = 0;
    zgetrf_(&n_, &n_, lu_.data(), &n_, piv_.data(), &info);
    if (info != 0) return false;
    // Pivot growth check in place of a condition estimate: the smallest |u_ii| against the
    // largest (a singular D leaves a pivot at rounding level).
    const Eigen::ArrayXd d = lu_.diagonal().cwiseAbs().array();
    return d.minCoeff() > 1e2 * std::numeric_limits<double>::epsilon() * d.maxCoeff();
  }
  /// X = D⁻¹B ('N') or D⁻ᵀB ('T') for the last factorisation.
  ComplexMatrix solve(const ComplexMatrix& b, char trans) {
    ComplexMatrix x = b;
    int nrhs = static_cast<int>(x.cols()), info = 0;
    zgetrs_(&trans, &n_, &nrhs, lu_.data(), &n_, piv_.data(), x.data(), &n_, &info);
    TMDFE_ASSERT(info == 0);
    return x;
  }

 private:
  int n_;
  Matrix K_, M_, C_, Kh_, G_;
  ComplexMatrix lu_;
  std::vector<int> piv_;
};

/// Factorisation of D(ω) and solves with D and Dᵀ: dense LU (LAPACK) or UMFPACK.
class PointSolver {
 public:
  PointSolver(const solver::DynamicSystem& sys, bool dense) {
    if (dense) {
      dense_ = std::make_unique<DenseLu>(sys);
      return;
    }
    sparse_ = std::make_unique<solver::DirectHarmonicSolver>(sys);
    // Dᵀ = D unless G is present (skew: Gᵀ = −G); then a second factorisation of Dᵀ.
    if (present(sys.G)) sparse_t_ = std::make_unique<solver::DirectHarmonicSolver>(transposed(sys));
  }
  ComplexVector solve(double omega, double spin, const ComplexVector& f) {
    omega_ = omega;
    spin_ = spin;
    if (dense_) {
      if (!dense_->factorise(omega, spin)) singular_at(omega, "dense LU");
      return dense_->solve(f, 'N').col(0);
    }
    ComplexMatrix q;
    if (sparse_->solve(omega, spin, f, q) != solver::HarmonicStatus::success) {
      singular_at(omega, "UMFPACK");
    }
    return q.col(0);
  }
  /// Λ = D⁻ᵀ L for the D of the last solve().
  ComplexMatrix solve_transposed(const ComplexMatrix& l) {
    if (dense_) return dense_->solve(l, 'T');
    if (!sparse_t_) return sparse_->lu().solve(l);
    ComplexMatrix x;
    if (sparse_t_->solve(omega_, spin_, l, x) != solver::HarmonicStatus::success) {
      singular_at(omega_, "UMFPACK, transposed");
    }
    return x;
  }

 private:
  std::unique_ptr<DenseLu> dense_;
  std::unique_ptr<solver::DirectHarmonicSolver> sparse_, sparse_t_;
  double omega_ = 0, spin_ = 0;
};

}  // namespace

HarmonicOutputs harmonic_outputs(const DesignModel& model, const Vector& p,
                                 const std::vector<ResponsePoint>& points,
                                 const std::vector<Output>& outputs, bool gradient,
                                 LinearAlgebra algebra, Index dense_limit) {
  const Index n = model.n_dofs();
  const Index np = model.n_parameters();
  const Index no = static_cast<Index>(outputs.size());
  TMDFE_ASSERT(p.size() == np);

  solver::DynamicSystem sys;
  model.assemble(p, sys);
  TMDFE_ASSERT(sys.n_dofs() == n);

  // ℓ_k(p) and, for model outputs, ∂ℓ_k/∂p_i (column i).
  Matrix ell(n, no);
  std::vector<Matrix> dell(static_cast<size_t>(no));
  std::vector<OutputFunctional> model_outputs;
  for (Index k = 0; k < no; ++k) {
    const Output& o = outputs[static_cast<size_t>(k)];
    if (o.model_output >= 0) {
      if (model_outputs.empty()) model_outputs = model.outputs(p);
      TMDFE_ASSERT(o.model_output < static_cast<Index>(model_outputs.size()));
      ell.col(k) = model_outputs[static_cast<size_t>(o.model_output)].ell;
      if (gradient) {
        dell[static_cast<size_t>(k)].resize(n, np);
        for (Index i = 0; i < np; ++i) {
          dell[static_cast<size_t>(k)].col(i) = model.output_derivative(p, o.model_output, i);
        }
      }
    } else {
      TMDFE_ASSERT(o.ell.size() == n);
      ell.col(k) = o.ell;
    }
  }

  std::vector<solver::DynamicSystem> dsys;
  if (gradient) {
    dsys.resize(static_cast<size_t>(np));
    for (Index i = 0; i < np; ++i) model.derivative(p, i, dsys[static_cast<size_t>(i)]);
  }

  const bool dense =
      algebra == LinearAlgebra::dense || (algebra == LinearAlgebra::automatic && n <= dense_limit);
  PointSolver solver(sys, dense);
  const ComplexMatrix ell_c = ell.cast<Complex>();

  HarmonicOutputs out;
  out.y.resize(no, static_cast<Index>(points.size()));
  if (gradient) out.dy.resize(points.size());
  for (size_t j = 0; j < points.size(); ++j) {
    const ResponsePoint& pt = points[j];
    TMDFE_ASSERT(pt.force.size() == n);
    const ComplexVector q = solver.solve(pt.omega, pt.spin, pt.force);
    out.y.col(static_cast<Index>(j)) = ell_c.transpose() * q;  // yₖ = ℓₖᵀq (no conjugate)
    if (pt.offset.size() > 0) {
      TMDFE_ASSERT(pt.offset.size() == no);
      out.y.col(static_cast<Index>(j)) += pt.offset;  // dy/dp unchanged
    }
    if (!gradient) continue;
    const ComplexMatrix lambda = solver.solve_transposed(ell_c);  // Dᵀλₖ = ℓₖ
    ComplexMatrix& dy = out.dy[j];
    dy.resize(no, np);
    for (Index i = 0; i < np; ++i) {
      const ComplexVector v = apply_derivative(dsys[static_cast<size_t>(i)], pt.omega, pt.spin, q);
      dy.col(i) = -(lambda.transpose() * v);
    }
    for (Index k = 0; k < no; ++k) {
      if (dell[static_cast<size_t>(k)].size() == 0) continue;
      dy.row(k) += (dell[static_cast<size_t>(k)].transpose().cast<Complex>() * q).transpose();
    }
  }
  return out;
}

}  // namespace tmdfe::absorber
