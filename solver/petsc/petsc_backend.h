#pragma once
/// \file PETSc and SLEPc behind Eigen types, for the ranks of tmdfe-petsc: the MPI session,
/// PETSc's graph partitioner, and the distributed K and M with their modal (SLEPc
/// Krylov–Schur, shift-and-invert on a MUMPS LDLᵀ, Sturm counts from MUMPS' inertia) and
/// static (MUMPS, or CG with GAMG) solves. Every function here is collective over
/// PETSC_COMM_WORLD: all ranks call it, in the same order. No PETSc header leaks out of it.
#include <memory>
#include <string>
#include <vector>

#include "common/types.h"
#include "solver/distributed_job.h"
#include "solver/modal_solver.h"

namespace tmdfe::solver::petsc {

/// SlepcInitialize / SlepcFinalize. PETSc reads its own options from PETSC_OPTIONS (e.g.
/// "-eps_view -mat_mumps_icntl_4 2"); the command line is the worker's own.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// "PETSc 3.18.5 / SLEPc 3.18.2"
  static std::string versions();

 private:
  int rank_ = 0, size_ = 1;
};

/// Rank 0's bytes on every rank.
void broadcast(std::string& bytes);
/// Every rank's bytes, on rank 0 (empty elsewhere).
std::vector<std::string> gather(const std::string& mine);
/// Ends every rank with exit code `code` (MPI_Abort): a rank that failed alone would leave
/// the others waiting in a collective call.
[[noreturn]] void abort_all(int code);

/// The rank of every vertex of a graph in compressed rows (fem::NodeGraph), from PETSc's
/// MatPartitioning (PT-Scotch in Debian's build; -mat_partitioning_type overrides); every
/// rank passes the whole graph and gets the whole answer. One rank: all zero.
std::vector<int> partition_graph(const std::vector<Index>& offsets,
                                 const std::vector<Index>& adjacency);

/// The distributed reduced K and M (MATAIJ; the eliminated supports break the 6-DOF blocks
/// that MATBAIJ would need, so the rows are scalar with PETSc's inode detection).
class Problem {
 public:
  /// `K_part`, `M_part`: this rank's contributions in the driver's reduced numbering (n × n,
  /// full symmetric storage); `petsc_row[r]`: the PETSc row of reduced DOF r, the rows of each
  /// rank contiguous and in rank order; `n_local`: the rows this rank owns.
  Problem(const SparseMatrix& K_part, const SparseMatrix& M_part, std::vector<Index> petsc_row,
          Index n_local);
  ~Problem();
  Problem(const Problem&) = delete;
  Problem& operator=(const Problem&) = delete;

  /// As solver::solve_modes; the modes on rank 0 only (other ranks: the eigenvalues), in the
  /// reduced numbering. The Sturm counts factorise K − σM with MUMPS' ICNTL(13) = 1, the
  /// setting under which its inertia counts the whole matrix on several ranks.
  ModalResult solve_modes(const ModalOptions& opts);
  /// K⁻¹ F on rank 0 (F whole on every rank). `near_null`: the rigid-body motions in the
  /// reduced numbering, GAMG's near-null space. Throws std::runtime_error with the reason
  /// when MUMPS finds K singular or CG does not converge.
  Matrix solve_static(const Matrix& F, StaticMethod method, double tolerance,
                      const Matrix& near_null, int& iterations);

  Index local_nonzeros() const;
  /// Entries of this rank's part of the last MUMPS factor (INFO(9)).
  double factor_entries() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tmdfe::solver::petsc
