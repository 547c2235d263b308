#pragma once
/// \file What the driver (tmdfe run --backend petsc) and the ranks of tmdfe-petsc exchange
/// through files: the request of one solve and its result, with each rank's figures.
/// Native binary (one build writes and reads it); hand-written, a few plain fields.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "common/types.h"
#include "solver/modal_solver.h"

namespace tmdfe::solver {

enum class JobKind : int { modal = 1, static_solve = 2 };

/// Linear solver of a static job: MUMPS Cholesky (LDLᵀ), or CG preconditioned by PETSc's
/// algebraic multigrid GAMG with the rigid-body modes as its near-null space.
enum class StaticMethod : int { direct = 0, cg_gamg = 1 };

struct DistributedJob {
  JobKind kind = JobKind::modal;
  /// The driver's reduced DOF count; the ranks check theirs against it.
  Index n_reduced = 0;
  ModalOptions modal;
  Matrix rhs;  ///< static: reduced loads, n_reduced × k
  StaticMethod static_method = StaticMethod::direct;
  double cg_tolerance = 1e-12;  ///< relative residual of CG + GAMG
};

/// One rank's share of the distributed system.
struct RankFigures {
  Index rows = 0;            ///< reduced DOFs it owns
  Index nonzeros = 0;        ///< of its rows of K (PETSc's local matrices)
  Index elements = 0;        ///< elements it assembled (beams, shells, springs, masses)
  double peak_rss = 0;       ///< bytes (getrusage)
  double factor_entries = 0; ///< MUMPS INFO(9) on this rank: entries of its part of the factor
};

struct DistributedResult {
  /// 0: solved (a modal result may still carry a failure status); else a failure of the
  /// static solve (message) reported as a NumericalError by the driver.
  int status = 0;
  std::string message;
  JobKind kind = JobKind::modal;  ///< the job's
  std::string backend;  ///< "PETSc 3.18.5 / SLEPc 3.18.2 on 2 MPI ranks"
  ModalResult modal;
  Matrix solution;      ///< static: n_reduced × k
  int iterations = 0;   ///< static CG iterations (largest over the columns)
  std::vector<RankFigures> ranks;
  PhaseTime read, partition, assembly, solve;  ///< rank 0's wall and CPU times
  Index edge_cut = 0;   ///< node-graph edges between ranks
};

/// The files of the exchange (model, job, result): written whole under a temporary name and
/// renamed, so that a reader never sees part of one; read whole. Both throw
/// std::runtime_error naming the file.
void write_exchange_file(const std::filesystem::path& path, const std::string& bytes);
std::string read_exchange_file(const std::filesystem::path& path);

std::string encode_job(const DistributedJob& job);
DistributedJob decode_job(std::string_view bytes);
std::string encode_result(const DistributedResult& r);
DistributedResult decode_result(std::string_view bytes);

}  // namespace tmdfe::solver
