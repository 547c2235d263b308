#include "solver/umfpack_solver.h"

#include <umfpack.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "common/progress.h"

namespace tmdfe::solver {

namespace {

// std::complex<double> is layout-compatible with double[2] ([complex.numbers]), which is
// exactly UMFPACK's "packed complex" storage (real and imaginary parts interleaved, Az = NULL).
const double* packed(const Complex* z) { return reinterpret_cast<const double*>(z); }
double* packed(Complex* z) { return reinterpret_cast<double*>(z); }

/// A in compressed storage, as UMFPACK's column pointers need: A itself or a compressed copy
/// in `storage`.
const ComplexSparse& compressed(const ComplexSparse& A, ComplexSparse& storage) {
  if (A.isCompressed()) return A;
  storage = A;
  storage.makeCompressed();
  return storage;
}

}  // namespace

const char* to_string(HarmonicStatus status) {
  switch (status) {
    case HarmonicStatus::success:
      return "success";
    case HarmonicStatus::singular:
      return "singular";
    case HarmonicStatus::failed:
      return "failed";
  }
  return "unknown";
}

struct UmfpackSolver::Impl {
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  void* symbolic = nullptr;
  void* numeric = nullptr;
  std::vector<Index> col_ptr;  ///< analysed pattern (kept: UMFPACK's solve needs it too)
  std::vector<Index> row_ind;
  /// Values of the last factorised matrix (solve's iterative refinement reads A).
  std::vector<Complex> values;
  mutable std::vector<int> wi;    ///< umfpack_zi_wsolve workspace: n ints
  mutable std::vector<double> w;  ///< and 10n doubles (with iterative refinement)

  Impl() {
    umfpack_zi_defaults(control);
    // D(ω) has a symmetric pattern (and is symmetric but for the gyroscopic part): the
    // symmetric strategy orders Aᵀ+A (METIS nested dissection, AMD fallback) and prefers
    // diagonal pivots. Measured on a 9 132-DOF grillage: 2.5e8 flops, 0.15 s per numeric
    // factorisation.
    control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    control[UMFPACK_ORDERING] = UMFPACK_ORDERING_METIS;
  }
  ~Impl() { free_all(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void free_numeric() {
    if (numeric) umfpack_zi_free_numeric(&numeric);
    numeric = nullptr;
  }
  void free_all() {
    free_numeric();
    if (symbolic) umfpack_zi_free_symbolic(&symbolic);
    symbolic = nullptr;
  }
};

UmfpackSolver::UmfpackSolver() : impl_(std::make_unique<Impl>()) {}

UmfpackSolver::~UmfpackSolver() = default;

HarmonicStatus UmfpackSolver::analyze_pattern(const ComplexSparse& A) {
  TMDFE_ASSERT(A.rows() == A.cols());
  Impl& s = *impl_;
  s.free_all();
  status_ = HarmonicStatus::failed;
  rcond_ = 0.0;
  n_ = A.rows();

  ComplexSparse storage;
  const ComplexSparse& a = compressed(A, storage);
  const Index nnz = a.nonZeros();
  s.col_ptr.assign(a.outerIndexPtr(), a.outerIndexPtr() + n_ + 1);
  s.row_ind.assign(a.innerIndexPtr(), a.innerIndexPtr() + nnz);
  s.values.assign(a.valuePtr(), a.valuePtr() + nnz);
  s.wi.assign(static_cast<size_t>(n_), 0);
  s.w.assign(10 * static_cast<size_t>(n_), 0.0);

  umfpack_status_ =
      umfpack_zi_symbolic(n_, n_, s.col_ptr.data(), s.row_ind.data(), packed(s.values.data()),
                          nullptr, &s.symbolic, s.control, s.info);
  ++n_symbolic_;
  if (umfpack_status_ != UMFPACK_OK) {
    s.free_all();
    return HarmonicStatus::failed;
  }
  // "Analysed, not yet factorised" is not a success: solve() stays forbidden.
  return HarmonicStatus::success;
}

HarmonicStatus UmfpackSolver::factorize(const ComplexSparse& A) {
  Impl& s = *impl_;
  s.free_numeric();
  status_ = HarmonicStatus::failed;
  rcond_ = 0.0;
  if (!s.symbolic) return status_;

  ComplexSparse storage;
  const ComplexSparse& a = compressed(A, storage);
  const Index nnz = a.nonZeros();
  const bool same_pattern = a.rows() == n_ && a.cols() == n_ &&
                            nnz == static_cast<Index>(s.row_ind.size()) &&
                            std::equal(s.col_ptr.begin(), s.col_ptr.end(), a.outerIndexPtr()) &&
                            std::equal(s.row_ind.begin(), s.row_ind.end(), a.innerIndexPtr());
  if (!same_pattern) {
    throw InternalError(
        "UmfpackSolver::factorize: the pattern differs from the one given to "
        "analyze_pattern");
  }
  s.values.assign(a.valuePtr(), a.valuePtr() + nnz);
  if (!std::all_of(s.values.begin(), s.values.end(), [](const Complex& z) {
        return std::isfinite(z.real()) && std::isfinite(z.imag());
      })) {
    return status_;
  }

  progress::Task task("UMFPACK LU factorisation, " + std::to_string(n_) + " DOF");
  umfpack_status_ = umfpack_zi_numeric(s.col_ptr.data(), s.row_ind.data(), packed(s.values.data()),
                                       nullptr, s.symbolic, &s.numeric, s.control, s.info);
  ++n_numeric_;
  if (umfpack_status_ == UMFPACK_WARNING_singular_matrix) {
    status_ = HarmonicStatus::singular;
  } else if (umfpack_status_ == UMFPACK_OK) {
    rcond_ = s.info[UMFPACK_RCOND];
    status_ = HarmonicStatus::success;
  } else {
    s.free_numeric();
  }
  return status_;
}

HarmonicStatus UmfpackSolver::compute(const ComplexSparse& A) {
  if (analyze_pattern(A) != HarmonicStatus::success) return status_;
  return factorize(A);
}

void UmfpackSolver::solve_in_place(const Complex* b, Complex* x) const {
  TMDFE_ASSERT(status_ == HarmonicStatus::success);
  const Impl& s = *impl_;
  double info[UMFPACK_INFO];
  const int rc = umfpack_zi_wsolve(UMFPACK_A, s.col_ptr.data(), s.row_ind.data(),
                                   packed(s.values.data()), nullptr, packed(x), nullptr, packed(b),
                                   nullptr, s.numeric, s.control, info, s.wi.data(), s.w.data());
  if (rc != UMFPACK_OK && rc != UMFPACK_WARNING_singular_matrix) {
    throw NumericalError("UMFPACK: solve failed (status " + std::to_string(rc) + ")");
  }
}

ComplexMatrix UmfpackSolver::solve(const ComplexMatrix& B) const {
  TMDFE_ASSERT(B.rows() == n_);
  ComplexMatrix X(n_, B.cols());
  for (Index j = 0; j < B.cols(); ++j) solve_in_place(B.col(j).data(), X.col(j).data());
  return X;
}

}  // namespace tmdfe::solver
