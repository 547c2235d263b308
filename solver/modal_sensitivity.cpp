#include "solver/modal_sensitivity.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace tmdfe::solver {

std::vector<int> eigenvalue_clusters(const Vector& lambda, double rel_tol, double lambda_scale) {
  const Index m = lambda.size();
  std::vector<int> id(m, -1);
  int next = 0;
  for (Index i = 0; i + 1 < m; ++i) {
    const double scale = std::max({std::abs(lambda(i)), std::abs(lambda(i + 1)), lambda_scale});
    if (std::abs(lambda(i + 1) - lambda(i)) <= rel_tol * scale) {
      if (id[i] < 0) id[i] = next++;
      id[i + 1] = id[i];
    }
  }
  return id;
}

EigenSensitivity eigen_sensitivity(const Vector& lambda, const Matrix& modes,
                                   const SparseMatrix& dK, const SparseMatrix& dM,
                                   double cluster_rel_tol) {
  const Index m = lambda.size();
  EigenSensitivity out;
  out.dlambda = Vector::Zero(m);
  out.dfreq_hz = Vector::Zero(m);
  // λ scale for clustering near zero: the largest |λ| of the set (rigid modes cluster only
  // with each other).
  const double scale = m ? lambda.cwiseAbs().maxCoeff() * 1e-12 : 0.0;
  out.cluster = eigenvalue_clusters(lambda, cluster_rel_tol, scale);
  const bool has_dm = dM.size() > 0 && dM.nonZeros() > 0;
  const Matrix dK_phi = dK * modes;
  const Matrix dM_phi = has_dm ? Matrix(dM * modes) : Matrix::Zero(modes.rows(), m);

  Index i = 0;
  while (i < m) {
    Index j = i + 1;
    while (out.cluster[i] >= 0 && j < m && out.cluster[j] == out.cluster[i]) ++j;
    if (j - i == 1) {
      out.dlambda(i) = modes.col(i).dot(dK_phi.col(i) - lambda(i) * dM_phi.col(i));
    } else {
      const double mean = lambda.segment(i, j - i).mean();
      const Matrix block = modes.middleCols(i, j - i).transpose() *
                           (dK_phi.middleCols(i, j - i) - mean * dM_phi.middleCols(i, j - i));
      const Eigen::SelfAdjointEigenSolver<Matrix> es(0.5 * (block + block.transpose()));
      out.dlambda.segment(i, j - i) = es.eigenvalues();
    }
    i = j;
  }
  for (Index k = 0; k < m; ++k) {
    const double f = std::sqrt(std::max(lambda(k), 0.0)) / (2 * std::numbers::pi);
    out.dfreq_hz(k) = f > 0 ? out.dlambda(k) / (8 * std::numbers::pi * std::numbers::pi * f) : 0;
  }
  return out;
}

namespace {
Matrix mac_from(const Matrix& ab, const Vector& aa, const Vector& bb) {
  Matrix mac(ab.rows(), ab.cols());
  for (Index i = 0; i < ab.rows(); ++i) {
    for (Index j = 0; j < ab.cols(); ++j) {
      const double den = aa(i) * bb(j);
      mac(i, j) = den > 0 ? ab(i, j) * ab(i, j) / den : 0.0;
    }
  }
  return mac;
}
}  // namespace

Matrix mac_matrix(const Matrix& A, const Matrix& B) {
  return mac_from(A.transpose() * B, A.colwise().squaredNorm().transpose(),
                  B.colwise().squaredNorm().transpose());
}

Matrix mac_matrix(const Matrix& A, const Matrix& B, const SparseMatrix& W) {
  const Matrix WA = W * A, WB = W * B;
  return mac_from(WA.transpose() * B, (A.cwiseProduct(WA)).colwise().sum().transpose(),
                  (B.cwiseProduct(WB)).colwise().sum().transpose());
}

std::vector<Index> pair_by_mac(const Matrix& mac, double min_mac) {
  const Index na = mac.rows(), nb = mac.cols();
  std::vector<Index> out(na, -1);
  std::vector<char> used_a(na, 0), used_b(nb, 0);
  for (Index round = 0; round < std::min(na, nb); ++round) {
    double best = -1;
    Index bi = -1, bj = -1;
    for (Index i = 0; i < na; ++i) {
      if (used_a[i]) continue;
      for (Index j = 0; j < nb; ++j) {
        if (!used_b[j] && mac(i, j) > best) best = mac(i, j), bi = i, bj = j;
      }
    }
    if (bi < 0 || best < min_mac) break;
    out[bi] = bj;
    used_a[bi] = used_b[bj] = 1;
  }
  return out;
}

}  // namespace tmdfe::solver
