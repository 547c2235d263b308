#include "solver/modal_lanczos.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace tmdfe::solver::detail {

namespace {

using ShiftInvertSolver =
    Spectra::SymGEigsShiftSolver<CholmodShiftInvertOp, Spectra::SparseSymMatProd<double>,
                                 Spectra::GEigsMode::ShiftInvert>;

}  // namespace

namespace {

ModeSet select(const ModeSet& s, const std::vector<Index>& idx) {
  ModeSet out;
  out.lambda.resize(static_cast<Index>(idx.size()));
  out.phi.resize(s.phi.rows(), static_cast<Index>(idx.size()));
  for (Index j = 0; j < out.size(); ++j) {
    out.lambda[j] = s.lambda[idx[j]];
    out.phi.col(j) = s.phi.col(idx[j]);
  }
  return out;
}

}  // namespace

void ModeSet::sort() {
  std::vector<Index> idx(static_cast<size_t>(size()));
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](Index a, Index b) { return lambda[a] < lambda[b]; });
  *this = select(*this, idx);
}

Index ModeSet::count_below(double sigma) const {
  return static_cast<Index>((lambda.array() < sigma).count());
}

ModeSet ModeSet::head(Index count) const {
  std::vector<Index> idx(static_cast<size_t>(std::min(count, size())));
  std::iota(idx.begin(), idx.end(), 0);
  return select(*this, idx);
}

ModeSet ModeSet::in_range(double lo, double hi) const {
  std::vector<Index> idx;
  for (Index j = 0; j < size(); ++j) {
    if (lambda[j] >= lo && lambda[j] < hi) idx.push_back(j);
  }
  return select(*this, idx);
}

Index run_lanczos(CholmodShiftInvertOp& op, const SparseMatrix& M, Index nev,
                  const ModalOptions& opts, ModeSet& found, RunStats& stats) {
  const Index n = static_cast<Index>(op.rows());
  const Index n_locked = found.size();
  // Spectra needs nev < ncv ≤ n; the deflated operator has only n − locked non-zero ν.
  nev = std::min(nev, n - 1 - n_locked);
  if (nev < 1) {
    stats.exhausted = true;
    return 0;
  }
  const Index ncv = std::min(n, lanczos_basis_size(nev));
  if (n_locked > 0) op.set_deflation(&found.phi, &found.lambda);

  Vector lambda;
  Matrix phi;
  try {
    Spectra::SparseSymMatProd<double> m_op(M);
    ShiftInvertSolver eigs(op, m_op, nev, ncv, op.shift());  // set_shift(same σ): no-op
    // Seeded random start vector, M-orthogonal to the locked modes. (Not pushed through the
    // operator: that start is dominated by the modes nearest σ, and was measured to cost the
    // other Ritz vectors 4 digits of M-orthogonality.)
    std::mt19937 rng(20240u + static_cast<unsigned>(stats.n_runs));
    std::uniform_real_distribution<double> uniform(-0.5, 0.5);
    Vector v0(n);
    for (Index i = 0; i < n; ++i) v0[i] = uniform(rng);
    if (n_locked > 0) v0 -= found.phi * (found.phi.transpose() * (M * v0));
    eigs.init(v0.data());
    eigs.compute(Spectra::SortRule::LargestMagn, opts.max_iterations, opts.tolerance,
                 Spectra::SortRule::SmallestAlge);
    stats.n_iterations += static_cast<int>(eigs.num_iterations());
    stats.all_converged = stats.all_converged && eigs.info() == Spectra::CompInfo::Successful;
    lambda = eigs.eigenvalues();  // converged pairs only; λ = σ + 1/ν
    phi = eigs.eigenvectors();
  } catch (const std::exception& e) {
    stats.error = e.what();
    stats.all_converged = false;
  }
  op.set_deflation(nullptr, nullptr);
  ++stats.n_runs;

  // After a deflated run, M-orthogonalise each new vector against the locked modes and the
  // ones added before it (Spectra's vectors are M-orthonormal among themselves, not after the
  // projection). A vector mostly inside that span is a rediscovered mode, not a new one.
  // First-run vectors are kept as Spectra returns them (M-orthonormal to rounding).
  Matrix new_phi(n, lambda.size());
  Matrix new_m_phi(n, lambda.size());  // M·φ of the accepted new vectors
  std::vector<double> new_lambda;
  Index added = 0;
  for (Index j = 0; j < lambda.size(); ++j) {
    Vector v = phi.col(j);
    Vector mv = M * v;
    if (n_locked > 0) {
      v -= found.phi * (found.phi.transpose() * mv);
      mv = M * v;
      const Vector c = new_phi.leftCols(added).transpose() * mv;
      v -= new_phi.leftCols(added) * c;
      mv -= new_m_phi.leftCols(added) * c;
    }
    const double m_norm = std::sqrt(v.dot(mv));
    if (!(m_norm > std::sqrt(0.5))) continue;
    new_phi.col(added) = v / m_norm;
    new_m_phi.col(added) = mv / m_norm;
    new_lambda.push_back(lambda[j]);
    ++added;
  }
  found.phi.conservativeResize(n, n_locked + added);
  found.lambda.conservativeResize(n_locked + added);
  found.phi.rightCols(added) = new_phi.leftCols(added);
  for (Index j = 0; j < added; ++j) found.lambda[n_locked + j] = new_lambda[j];
  return added;
}

bool dense_modes(const SparseMatrix& K, const SparseMatrix& M, double sigma, ModeSet& modes) {
  const Index n = static_cast<Index>(K.rows());
  const Matrix m(M);
  const Eigen::LLT<Matrix> llt(Matrix(K) - sigma * m);
  if (llt.info() != Eigen::Success) return false;
  Matrix c = llt.matrixL().solve(m);              // L⁻¹M
  c = llt.matrixL().solve(c.transpose()).eval();  // L⁻¹ M L⁻ᵀ
  c = 0.5 * (c + c.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(c);
  if (eig.info() != Eigen::Success) return false;
  const Vector& nu = eig.eigenvalues();  // ascending ν: descending λ for ν > 0
  const double nu_floor =
      100.0 * n * std::numeric_limits<double>::epsilon() * nu.cwiseAbs().maxCoeff();
  Index count = 0;
  while (count < n && nu[n - 1 - count] > nu_floor) ++count;
  const Matrix y = eig.eigenvectors().rightCols(count).rowwise().reverse();
  const Vector nu_kept = nu.tail(count).reverse();
  modes.lambda = (1.0 / nu_kept.array() + sigma).matrix();
  modes.phi = llt.matrixU().solve(y) * nu_kept.cwiseSqrt().cwiseInverse().asDiagonal();
  return true;
}

void purify(CholmodShiftInvertOp& op, const SparseMatrix& K, const SparseMatrix& M,
            ModeSet& modes) {
  const Index n = static_cast<Index>(op.rows()), count = modes.size();
  if (count == 0) return;
  op.set_deflation(nullptr, nullptr);
  Matrix psi(n, count);
  for (Index j = 0; j < count; ++j) {
    const Vector m_phi = M * modes.phi.col(j);
    op.perform_op(m_phi.data(), psi.col(j).data());
    psi.col(j) /= std::sqrt(psi.col(j).dot(M * psi.col(j)));  // ψ ≈ ν φ: rescale to B ≈ I
  }
  Matrix a = psi.transpose() * (K * psi);
  Matrix b = psi.transpose() * (M * psi);
  a = 0.5 * (a + a.transpose()).eval();
  b = 0.5 * (b + b.transpose()).eval();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> ritz(a, b);
  if (ritz.info() != Eigen::Success) return;
  modes.lambda = ritz.eigenvalues();
  modes.phi = psi * ritz.eigenvectors();
}

Index sturm_nudged(MumpsInertia& mumps, CholmodSolver& ldlt, const SparseMatrix& K,
                   const SparseMatrix& M, double& sigma, double step, int& n_factorizations) {
  {
    double s = sigma, d = step;
    for (int attempt = 0; attempt < 4; ++attempt, d *= 10.0) {
      if (attempt > 0) s += d;
      ++n_factorizations;
      const InertiaStatus st = mumps.factorize(K, s, &M);
      if (st == InertiaStatus::success) {
        sigma = s;
        return mumps.n_negative();
      }
      if (st == InertiaStatus::failed) break;
    }
  }
  // CHOLMOD's LDLᵀ from the original shift: its failure names the singular column.
  for (int attempt = 0; attempt < 4; ++attempt, step *= 10.0) {
    if (attempt > 0) sigma += step;
    ++n_factorizations;
    if (ldlt.factorize(K, sigma, &M) == FactorStatus::success) return ldlt.n_negative_pivots();
    if (ldlt.status() != FactorStatus::singular) return -1;
  }
  return -1;
}

}  // namespace tmdfe::solver::detail
