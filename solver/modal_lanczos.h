#pragma once
/// \file Internals of solve_modes (not a public interface): the growing set of computed modes,
/// one Spectra shift-invert Lanczos run that deflates the modes already found, and a Sturm
/// count that steps off a singular shift.
#include <string>

#include "common/types.h"
#include "solver/cholmod_shift_invert_op.h"
#include "solver/modal_solver.h"

namespace tmdfe::solver::detail {

/// Eigenpairs computed so far: M-orthonormal columns of `phi`, in the order found until sort().
/// Contiguous, so that it serves directly as the deflation basis.
struct ModeSet {
  Vector lambda;
  Matrix phi;

  Index size() const { return static_cast<Index>(lambda.size()); }
  void sort();  ///< ascending λ
  Index count_below(double sigma) const;
  ModeSet head(Index count) const;
  /// The modes with lo ≤ λ < hi, in the current order.
  ModeSet in_range(double lo, double hi) const;
};

struct RunStats {
  int n_runs = 0;
  int n_iterations = 0;
  bool all_converged = true;
  std::string error;  ///< text of an exception thrown inside Spectra, if any
  /// A run was asked for with n − locked ≤ 1: Lanczos has no room for a new mode.
  bool exhausted = false;
};

/// One Lanczos run for the nev eigenvalues nearest op.shift() (op already factorised there),
/// deflating the modes in `found` (see CholmodShiftInvertOp::set_deflation). The converged new
/// modes are M-orthogonalised against `found` and appended; returns how many were added.
Index run_lanczos(CholmodShiftInvertOp& op, const SparseMatrix& M, Index nev,
                  const ModalOptions& opts, ModeSet& found, RunStats& stats);

/// Number of eigenvalues below sigma from the LDLᵀ inertia of K − σM. While K − σM is singular
/// at working precision, moves sigma by step, 10·step, 100·step (sigma is updated): a pivot
/// below its rounding bound near an eigenvalue of an ill-conditioned pencil is not a mechanism.
/// Returns -1 if it never factorises; `ldlt` then holds the failure (status, column).
Index sturm_nudged(CholmodSolver& ldlt, const SparseMatrix& K, const SparseMatrix& M, double& sigma,
                   double step, int& n_factorizations);

}  // namespace tmdfe::solver::detail
