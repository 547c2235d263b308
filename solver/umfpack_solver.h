#pragma once
/// \file Complex sparse LU by UMFPACK (packed-complex `umfpack_zi_*` interface): symbolic
/// analysis once per pattern, numeric factorisation per value set (one per frequency), many
/// solves. Eigen's analyzePattern/factorize/solve/info pattern; status, not throw.
#include <memory>
#include <vector>

#include "common/types.h"

namespace tmdfe::solver {

using ComplexVector = Eigen::VectorXcd;
using ComplexMatrix = Eigen::MatrixXcd;
using ComplexSparse = Eigen::SparseMatrix<Complex, Eigen::ColMajor, Index>;

/// Outcome of a complex factorisation or a harmonic solve.
enum class HarmonicStatus {
  success,
  singular,  ///< an exactly zero pivot (e.g. undamped system at a natural frequency)
  failed,    ///< not analysed, out of memory, non-finite values, or another UMFPACK error
};

/// "success", "singular", "failed".
const char* to_string(HarmonicStatus status);

/// Complex unsymmetric LU factorisation P·A·Q = L·U by UMFPACK 5.x.
/// Not thread-safe: solve() reuses internal workspace.
class UmfpackSolver {
 public:
  UmfpackSolver();
  ~UmfpackSolver();
  UmfpackSolver(const UmfpackSolver&) = delete;
  UmfpackSolver& operator=(const UmfpackSolver&) = delete;

  /// Column ordering and symbolic factorisation of A's pattern (A square; its values guide
  /// UMFPACK's strategy choice but are not kept). The pattern is kept for factorize().
  /// Returns success or failed (see umfpack_status()).
  HarmonicStatus analyze_pattern(const ComplexSparse& A);
  /// Numeric factorisation of A, whose compressed pattern must be identical to the one given
  /// to analyze_pattern (checked; a different pattern is a misuse → InternalError).
  HarmonicStatus factorize(const ComplexSparse& A);
  /// analyze_pattern(A) then factorize(A).
  HarmonicStatus compute(const ComplexSparse& A);

  /// X = A⁻¹ B, column by column (UMFPACK's default iterative refinement included).
  /// Precondition: the last factorize() returned success.
  ComplexMatrix solve(const ComplexMatrix& B) const;
  /// x = A⁻¹ b for one column of rows() entries; b and x must not alias.
  void solve_in_place(const Complex* b, Complex* x) const;

  HarmonicStatus status() const { return status_; }
  /// Raw UMFPACK status code of the last call (UMFPACK_OK = 0; 1 = singular warning).
  int umfpack_status() const { return umfpack_status_; }
  /// UMFPACK's cheap reciprocal condition estimate min|Uᵢᵢ| / max|Uᵢᵢ| (0 when singular).
  double rcond() const { return rcond_; }
  Index rows() const { return n_; }
  /// Number of symbolic / numeric factorisations done so far (to verify symbolic reuse).
  int n_symbolic() const { return n_symbolic_; }
  int n_numeric() const { return n_numeric_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  HarmonicStatus status_ = HarmonicStatus::failed;
  int umfpack_status_ = 0;
  double rcond_ = 0.0;
  Index n_ = 0;
  int n_symbolic_ = 0;
  int n_numeric_ = 0;
};

}  // namespace tmdfe::solver
