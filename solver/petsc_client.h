#pragma once
/// \file The driver's side of the PETSc backend: each solve writes a job file, runs
/// `mpirun -np N tmdfe-petsc MODEL JOB RESULT` and reads the result back.
///
/// Why a separate program and not `mpirun -np N tmdfe`: Debian's Ipopt links the sequential
/// MUMPS, whose MPI stub library (libmpiseq) defines MPI_Init and the dmumps_* symbols
/// again; it cannot share a process with OpenMPI and the parallel MUMPS that PETSc uses.
/// tmdfe-petsc links neither Ipopt nor the sequential MUMPS.
#include <filesystem>
#include <string>
#include <vector>

#include "solver/distributed_job.h"
#include "solver/distributed_solver.h"

namespace tmdfe::solver {

struct ProcessLaunch {
  int ranks = 1;
  /// The launcher and its options, split on spaces ("mpirun", or TMDFE_MPIRUN such as
  /// "srun --mpi=pmix"); `-np N` follows it.
  std::string launcher = "mpirun";
  std::filesystem::path worker;   ///< the tmdfe-petsc executable
  std::filesystem::path workdir;  ///< where the model, job and result files go (removed after)
  bool verbose = false;           ///< the ranks print their phases on stderr
};

class PetscProcessSolver final : public DistributedSolver {
 public:
  /// `model`: fem::serialize_model of the driver's model; `n_reduced`: its reduced DOF count.
  PetscProcessSolver(std::string model, Index n_reduced, StaticMethod static_method,
                     ProcessLaunch launch);
  ~PetscProcessSolver() override;
  PetscProcessSolver(const PetscProcessSolver&) = delete;
  PetscProcessSolver& operator=(const PetscProcessSolver&) = delete;

  std::string describe() const override;
  ModalResult solve_modes(const ModalOptions& opts) override;
  Matrix solve_static(const Matrix& F) override;
  /// The figures of every solve so far, in order (each rank's rows, memory, times).
  const std::vector<DistributedResult>& history() const { return history_; }

 private:
  DistributedResult run(const DistributedJob& job);
  std::filesystem::path model_path_;
  Index n_reduced_;
  StaticMethod static_method_;
  ProcessLaunch launch_;
  std::string backend_;
  std::vector<DistributedResult> history_;
};

/// The tmdfe-petsc next to the running executable, or empty when there is none.
std::filesystem::path find_petsc_worker();

}  // namespace tmdfe::solver
