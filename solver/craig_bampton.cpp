#include "solver/craig_bampton.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "solver/cholmod_solver.h"

namespace tmdfe::solver {

namespace {

/// P·A·Pᵀ blocks of a sparse matrix for the index split (b, i): the rows/columns picked.
SparseMatrix pick(const SparseMatrix& A, const std::vector<Index>& rows,
                  const std::vector<Index>& cols, Index n) {
  std::vector<Index> row_pos(n, -1), col_pos(n, -1);
  for (std::size_t k = 0; k < rows.size(); ++k) row_pos[rows[k]] = static_cast<Index>(k);
  for (std::size_t k = 0; k < cols.size(); ++k) col_pos[cols[k]] = static_cast<Index>(k);
  std::vector<Triplet> t;
  for (Index j = 0; j < A.outerSize(); ++j) {
    if (col_pos[j] < 0) continue;
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      if (row_pos[it.row()] >= 0) t.emplace_back(row_pos[it.row()], col_pos[j], it.value());
    }
  }
  SparseMatrix out(static_cast<Index>(rows.size()), static_cast<Index>(cols.size()));
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

SparseMatrix project(const SparseMatrix& A, const Matrix& T) {
  if (A.size() == 0 || A.nonZeros() == 0) return SparseMatrix();
  const Matrix r = T.transpose() * (A * T);
  return r.sparseView();
}

}  // namespace

CraigBamptonModel craig_bampton(const DynamicSystem& sys, const std::vector<Index>& boundary,
                                const CraigBamptonOptions& options) {
  const Index n = sys.n_dofs();
  if (boundary.empty()) throw InputError("Craig–Bampton: the boundary (interface) DOF list is empty");
  std::vector<char> is_b(n, 0);
  for (Index b : boundary) {
    if (b < 0 || b >= n) throw InputError("Craig–Bampton: boundary DOF " + std::to_string(b) +
                                          " is outside 0.." + std::to_string(n - 1));
    if (is_b[b]) throw InputError("Craig–Bampton: boundary DOF " + std::to_string(b) + " is listed twice");
    is_b[b] = 1;
  }
  std::vector<Index> interior;
  for (Index i = 0; i < n; ++i) {
    if (!is_b[i]) interior.push_back(i);
  }
  const Index nb = static_cast<Index>(boundary.size()), ni = static_cast<Index>(interior.size());

  CraigBamptonModel out;
  out.boundary = boundary;
  Matrix psi(ni, nb);
  Matrix phi(ni, 0);
  if (ni > 0) {
    const SparseMatrix Kii = pick(sys.K, interior, interior, n);
    const SparseMatrix Mii = pick(sys.M, interior, interior, n);
    const SparseMatrix Kib = pick(sys.K, interior, boundary, n);
    CholmodSolver chol(FactorKind::supernodal_llt);
    chol.analyze_pattern(Kii);
    if (chol.factorize(Kii) != FactorStatus::success) {
      throw NumericalError(
          "Craig–Bampton: the stiffness of the interior with the interface held is not positive "
          "definite (a mechanism remains when the boundary DOFs are fixed)");
    }
    psi = -chol.solve(Matrix(Kib));  // static constraint modes

    ModalOptions mo = options.modal;
    if (options.cutoff_hz > 0) {
      mo.band_hz_min = 0;
      mo.band_hz_max = options.cutoff_hz;
    } else {
      mo.n_modes = std::min<int>(options.n_modes, static_cast<int>(ni) - 1);
    }
    if (mo.n_modes > 0 || mo.band_hz_max > 0) {
      const ModalResult r = solve_modes(Kii, Mii, mo);
      if (r.status != ModalStatus::success) {
        throw NumericalError("Craig–Bampton: fixed-interface modes failed: " + r.message);
      }
      phi = r.modes;
      out.interface_eigenvalues = r.eigenvalues;
    }
  }
  const Index m = phi.cols();
  out.T = Matrix::Zero(n, nb + m);
  for (Index k = 0; k < nb; ++k) out.T(boundary[k], k) = 1.0;
  for (Index r = 0; r < ni; ++r) {
    out.T.row(interior[r]).head(nb) = psi.row(r);
    out.T.row(interior[r]).tail(m) = phi.row(r);
  }
  out.reduced.K = project(sys.K, out.T);
  out.reduced.M = project(sys.M, out.T);
  out.reduced.C = project(sys.C, out.T);
  out.reduced.Kh = project(sys.Kh, out.T);
  out.reduced.G = project(sys.G, out.T);
  return out;
}

}  // namespace tmdfe::solver
