#pragma once
/// \file Dense generalised eigen solve for small models (all modes at once), used by
/// solve_modes (ModalOptions::dense_limit) where Lanczos needs nev < n and a full spectrum costs microseconds.
#include "solver/modal_solver.h"

namespace tmdfe::solver {

/// Every eigenpair of K φ = λ M φ from the dense symmetric problem
/// L⁻¹ M L⁻ᵀ ψ = θ ψ with K − σM = L Lᵀ (σ < 0), λ = σ + 1/θ, φ = L⁻ᵀ ψ / √θ; θ = 0 (a
/// massless direction) is an infinite eigenvalue and is dropped. The modes asked for by `opts`
/// (lowest n, or a band) are returned; the Sturm fields count the full spectrum, which is
/// exact here.
ModalResult solve_modes_dense(const SparseMatrix& K, const SparseMatrix& M,
                              const ModalOptions& opts);

}  // namespace tmdfe::solver
