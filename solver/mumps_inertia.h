#pragma once
/// \file Inertia (Sturm count) of K − σM by MUMPS' multifrontal symmetric-indefinite LDLᵀ
/// with 1×1 and 2×2 pivoting (sequential MUMPS, METIS ordering). It replaces CHOLMOD's
/// simplicial LDLᵀ (no pivoting, one column at a time) for the Sturm checks of the modal
/// solver: the same count at supernodal speed, and stable on indefinite matrices.
#include <memory>
#include <string>

#include "common/types.h"

namespace tmdfe::solver {

enum class InertiaStatus {
  success,
  singular,  ///< a null pivot was detected (K − σM singular at working precision)
  failed,    ///< MUMPS error (message() says which; e.g. out of memory)
};

class MumpsInertia {
 public:
  MumpsInertia();
  ~MumpsInertia();
  MumpsInertia(const MumpsInertia&) = delete;
  MumpsInertia& operator=(const MumpsInertia&) = delete;

  /// Symbolic analysis (ordering) of the pattern of A (symmetric, full or upper storage);
  /// every later matrix must have its non-zeros inside this pattern.
  void analyze_pattern(const SparseMatrix& pattern);
  /// Factorises A = K − σM (M optional: then A = K − σI is NOT meant; M = nullptr means σ
  /// is ignored and A = K). Analyses the pattern of K first if analyze_pattern was not called.
  InertiaStatus factorize(const SparseMatrix& K, double sigma, const SparseMatrix* M);
  /// Negative pivots of the last successful factorisation = eigenvalues of (K, M) below σ.
  Index n_negative() const { return n_negative_; }
  /// Null pivots detected by the last factorisation.
  Index n_null() const { return n_null_; }
  /// Entries of the factors (MUMPS INFOG(29)), for reports.
  long long factor_entries() const { return factor_entries_; }
  const std::string& message() const { return message_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Index n_negative_ = 0, n_null_ = 0;
  long long factor_entries_ = 0;
  std::string message_;
};

}  // namespace tmdfe::solver
