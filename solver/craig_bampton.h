#pragma once
/// \file Craig–Bampton component-mode synthesis (Craig & Bampton 1968, AIAA J. 6(7)):
/// a structure reduced to its interface (boundary) DOFs plus fixed-interface normal modes,
///   u = T [u_b; η],  T = [I 0; Ψ Φ] (rows: boundary, interior),
///   Ψ = −K_ii⁻¹ K_ib (static constraint modes), Φ = lowest modes of (K_ii, M_ii).
/// The reduced matrices Tᵀ A T are dense ((n_b + m)², small); statics on the boundary are
/// exact, dynamics converge with the number of kept modes. Matrices in, matrices out.
#include <string>
#include <vector>

#include "common/types.h"
#include "solver/harmonic_solver.h"
#include "solver/modal_solver.h"

namespace tmdfe::solver {

struct CraigBamptonOptions {
  /// Fixed-interface modes kept: every mode up to cutoff_hz (when > 0), else the lowest
  /// n_modes. A cut-off of 1.5–2× the top of the band of interest is the usual choice.
  double cutoff_hz = 0;
  int n_modes = 20;
  ModalOptions modal;  ///< passed to solve_modes (n_modes / band set from the above)
};

struct CraigBamptonModel {
  std::vector<Index> boundary;  ///< DOFs of the full system kept physically, in given order
  /// n_full × (n_b + m): columns 0..n_b−1 the constraint modes (unit motion of one boundary
  /// DOF, the others held), then the m fixed-interface modes.
  Matrix T;
  DynamicSystem reduced;  ///< Tᵀ{K, M, C, K_h, G}T (sparse storage of dense blocks)
  Vector interface_eigenvalues;  ///< λ of the kept fixed-interface modes (rad²/s²)
  Index n_boundary() const { return static_cast<Index>(boundary.size()); }
  Index n_modes() const { return interface_eigenvalues.size(); }
};

/// Reduces `sys` to the boundary DOFs plus fixed-interface modes. Throws NumericalError when
/// K_ii is not positive definite (the structure with its interface held still has a mechanism)
/// or the interior eigen solve fails; InputError for an empty or repeated boundary DOF.
CraigBamptonModel craig_bampton(const DynamicSystem& sys, const std::vector<Index>& boundary,
                                const CraigBamptonOptions& options = {});

}  // namespace tmdfe::solver
