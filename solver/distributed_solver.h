#pragma once
/// \file A solver of the reduced K and M that lives outside this process: the PETSc/SLEPc
/// backend (tmdfe run --backend petsc), whose ranks assemble their own parts of the model.
/// The study hands it the same requests as the serial solvers and gets the same results, in
/// the same reduced numbering.
#include <string>

#include "common/types.h"
#include "solver/modal_solver.h"

namespace tmdfe::solver {

class DistributedSolver {
 public:
  virtual ~DistributedSolver() = default;
  /// "PETSc 3.18.5 / SLEPc 3.18.2 on 2 MPI ranks" (for the log and the summary).
  virtual std::string describe() const = 0;
  /// As solve_modes(K, M, opts) of the model's reduced K and M; the modes in the reduced
  /// numbering of the driver's Constraints. Failures come back in ModalResult::status.
  virtual ModalResult solve_modes(const ModalOptions& opts) = 0;
  /// K⁻¹ F (F: reduced loads, a column each). Throws NumericalError when K is singular or
  /// the iterative solver does not converge.
  virtual Matrix solve_static(const Matrix& F) = 0;
};

}  // namespace tmdfe::solver
