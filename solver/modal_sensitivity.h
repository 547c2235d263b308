#pragma once
/// \file First-order eigenvalue sensitivities and mode pairing by MAC.
///
/// For K φ = λ M φ with mass-normalised φ, a simple eigenvalue moves as
///   dλ/dp = φᵀ (∂K/∂p − λ ∂M/∂p) φ                       (Fox & Kapoor 1968).
/// A repeated eigenvalue (a cluster of nearly equal λ) is not differentiable as single
/// branches: its directional derivatives are the eigenvalues of the r×r matrix
///   Φ_cᵀ (∂K/∂p − λ̄ ∂M/∂p) Φ_c  (λ̄ the cluster mean)
/// (Lancaster 1964; Seyranian, Lund & Olhoff 1994), valid for this one parameter; the
/// rotated modes Φ_c Y that diagonalise it are the ones that split off smoothly.
#include <vector>

#include "common/types.h"

namespace tmdfe::solver {

struct EigenSensitivity {
  /// dλᵢ/dp (rad²/s² per unit p), per mode. Within a cluster: the sorted eigenvalues of
  /// the cluster's derivative matrix (each is the slope of one branch).
  Vector dlambda;
  /// df/dp (Hz per unit p) = dλ/dp / (8π² f); 0 where f = 0.
  Vector dfreq_hz;
  /// Cluster id per mode (modes sharing an id are repeated); -1 for a simple eigenvalue.
  std::vector<int> cluster;
};

/// Clusters: consecutive eigenvalues with |λ_{i+1} − λ_i| ≤ rel_tol · max(|λ_i|, λ_scale)
/// count as repeated. λ_scale guards rigid modes at λ ≈ 0 (e.g. λ of the first elastic mode).
std::vector<int> eigenvalue_clusters(const Vector& lambda, double rel_tol, double lambda_scale);

/// Sensitivities of every mode in (lambda, modes) (ascending, mass-normalised, n × m) to
/// one parameter with derivative matrices dK, dM (n × n; an empty dM = 0).
EigenSensitivity eigen_sensitivity(const Vector& lambda, const Matrix& modes,
                                   const SparseMatrix& dK, const SparseMatrix& dM,
                                   double cluster_rel_tol = 1e-6);

/// Modal assurance criterion MAC(a, b) = |aᵀb|² / ((aᵀa)(bᵀb)), optionally through a weight
/// W (e.g. M: |aᵀWb|² / ((aᵀWa)(bᵀWb))). Matrix of all pairs: rows = columns of A.
Matrix mac_matrix(const Matrix& A, const Matrix& B);
Matrix mac_matrix(const Matrix& A, const Matrix& B, const SparseMatrix& W);

/// Pairs each column of A with a distinct column of B by MAC (greedy on the largest
/// remaining MAC; result[i] = column of B, or -1 when A has more columns or the best MAC is
/// below min_mac).
std::vector<Index> pair_by_mac(const Matrix& mac, double min_mac = 0.0);

}  // namespace tmdfe::solver
