#include "absorber/h2_response.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "common/error.h"

namespace tmdfe::absorber {

namespace {

Matrix dense_or_zero(const SparseMatrix& a, Index n) {
  if (a.rows() == 0 || a.cols() == 0) return Matrix::Zero(n, n);
  return Matrix(a);
}

/// Lower block row of A: [−M⁻¹K, −M⁻¹C_eff].
struct StateSpace {
  Matrix A, B;
};

StateSpace state_space(const Matrix& minv, const Matrix& K, const Matrix& C, const Matrix& F) {
  const Index n = K.rows();
  StateSpace s;
  s.A = Matrix::Zero(2 * n, 2 * n);
  s.A.topRightCorner(n, n).setIdentity();
  s.A.bottomLeftCorner(n, n) = -minv * K;
  s.A.bottomRightCorner(n, n) = -minv * C;
  s.B = Matrix::Zero(2 * n, F.cols());
  s.B.bottomRows(n) = minv * F;
  return s;
}

}  // namespace

Matrix lyapunov_solve(const Matrix& A, const Matrix& W) {
  const Index N = A.rows();
  TMDFE_ASSERT(A.cols() == N && W.rows() == N && W.cols() == N);
  const Eigen::ComplexSchur<Matrix> schur(A);
  if (schur.info() != Eigen::Success) throw NumericalError("Lyapunov: Schur form failed");
  const solver::ComplexMatrix& T = schur.matrixT();
  const solver::ComplexMatrix& U = schur.matrixU();
  for (Index i = 0; i < N; ++i) {
    if (!(T(i, i).real() < 0)) {
      throw NumericalError(
          "H2 response: the state matrix has an eigenvalue with Re λ = " +
          std::to_string(T(i, i).real()) +
          " ≥ 0 (an undamped or unstable mode); the mean-square response is infinite");
    }
  }
  // T Y + Y Tᴴ = C̃, C̃ = −Uᴴ W U. Column j involves Y_{:,k} for k ≥ j (Tᴴ lower triangular):
  // (T + conj(T_jj) I) Y_{:,j} = C̃_{:,j} − Σ_{k>j} conj(T_jk) Y_{:,k}.
  const solver::ComplexMatrix c = -(U.adjoint() * W.cast<Complex>() * U);
  solver::ComplexMatrix Y(N, N);
  for (Index j = N - 1; j >= 0; --j) {
    solver::ComplexVector rhs = c.col(j);
    for (Index k = j + 1; k < N; ++k) rhs -= std::conj(T(j, k)) * Y.col(k);
    solver::ComplexMatrix shifted = T;
    shifted.diagonal().array() += std::conj(T(j, j));
    Y.col(j) = shifted.triangularView<Eigen::Upper>().solve(rhs);
  }
  const Matrix X = (U * Y * U.adjoint()).real();
  return 0.5 * (X + X.transpose());
}

Matrix lyapunov_solve_kronecker(const Matrix& A, const Matrix& W) {
  const Index N = A.rows();
  const Matrix I = Matrix::Identity(N, N);
  Matrix big = Matrix::Zero(N * N, N * N);
  // vec(AX) = (I⊗A) vec X, vec(XAᵀ) = (A⊗I) vec X (column-major vec).
  for (Index a = 0; a < N; ++a) {
    for (Index b = 0; b < N; ++b) {
      big.block(a * N, b * N, N, N) += I(a, b) * A + A(a, b) * I;
    }
  }
  const Vector w = Eigen::Map<const Vector>(W.data(), N * N);
  const Vector x = big.partialPivLu().solve(-w);
  return Eigen::Map<const Matrix>(x.data(), N, N);
}

double h2_response(const DesignModel& model, const Vector& p, const WhiteNoiseLoad& load,
                   const std::vector<Output>& outputs, Vector* grad) {
  const Index n = model.n_dofs();
  TMDFE_ASSERT(load.forces.rows() == n);
  solver::DynamicSystem sys;
  model.assemble(p, sys);
  if (sys.Kh.rows() > 0 && sys.Kh.nonZeros() > 0 && Matrix(sys.Kh).norm() > 0) {
    throw InputError(SourceLocation{}, "objective.h2",
                     "the model has hysteretic damping K_h; expected viscous damping only (a "
                     "loss factor has no time-domain model for white noise)");
  }
  const Matrix K = dense_or_zero(sys.K, n), M = dense_or_zero(sys.M, n);
  const Matrix C = dense_or_zero(sys.C, n) + load.spin * dense_or_zero(sys.G, n);
  const Eigen::LLT<Matrix> mllt(M);
  if (mllt.info() != Eigen::Success) {
    throw NumericalError(
        "H2 response: M is not positive definite (a massless DOF); condense "
        "it out first");
  }
  const Matrix minv = mllt.solve(Matrix::Identity(n, n));
  const StateSpace s = state_space(minv, K, C, load.forces);
  // Solve in the balanced state S x (S = diag(√M_ii, √M_ii)): the lower blocks become
  // ≈ M^{-1/2} K M^{-1/2}, and the Schur form of bodies with very different masses and
  // inertias keeps its accuracy. P = S⁻¹ P̃ S⁻¹ with Ã = S A S⁻¹, B̃ = S B.
  Vector sd(2 * n);
  for (Index i = 0; i < n; ++i) sd[i] = sd[n + i] = std::sqrt(M(i, i));
  const Vector si = sd.cwiseInverse();
  const Matrix a_bal = sd.asDiagonal() * s.A * si.asDiagonal();
  const Matrix b_bal = sd.asDiagonal() * s.B;
  const Matrix P =
      si.asDiagonal() * lyapunov_solve(a_bal, b_bal * b_bal.transpose()) * si.asDiagonal();

  // Output weight on the state: Σ w_k c_kᵀc_k with c_k = [ℓ_kᵀ, 0].
  Matrix Wo = Matrix::Zero(2 * n, 2 * n);
  for (const Output& o : outputs) {
    if (o.model_output >= 0) {
      throw InputError(SourceLocation{}, "objective.h2.outputs." + o.name,
                       "a p-dependent output; expected a fixed ℓ for the H2 objective");
    }
    TMDFE_ASSERT(o.ell.size() == n);
    Wo.topLeftCorner(n, n) += o.weight * o.ell * o.ell.transpose();
  }
  const double J = (Wo.cwiseProduct(P)).sum();  // Σ w_k c_k P c_kᵀ = tr(Wo P)
  if (grad == nullptr) return J;

  // Aᵀ Q + Q A + Wo = 0 balanced the same way: Q = S Q̃ S, Ãᵀ Q̃ + Q̃ Ã + S⁻¹ Wo S⁻¹ = 0.
  const Matrix Q = sd.asDiagonal() *
                   lyapunov_solve(a_bal.transpose(), si.asDiagonal() * Wo * si.asDiagonal()) *
                   sd.asDiagonal();
  const Index np = model.n_parameters();
  grad->resize(np);
  for (Index i = 0; i < np; ++i) {
    solver::DynamicSystem d;
    model.derivative(p, i, d);
    const Matrix dK = dense_or_zero(d.K, n), dM = dense_or_zero(d.M, n);
    const Matrix dC = dense_or_zero(d.C, n) + load.spin * dense_or_zero(d.G, n);
    // ∂(M⁻¹X) = M⁻¹(∂X − ∂M M⁻¹X): lower block row of ∂A, and ∂B = [0; −M⁻¹∂M M⁻¹F].
    Matrix dA = Matrix::Zero(2 * n, 2 * n);
    dA.bottomLeftCorner(n, n) = -minv * (dK - dM * (minv * K));
    dA.bottomRightCorner(n, n) = -minv * (dC - dM * (minv * C));
    Matrix dB = Matrix::Zero(2 * n, s.B.cols());
    dB.bottomRows(n) = -minv * (dM * (minv * load.forces));
    // tr(Q ∂A P) = Σ (Q ∘ (∂A P)ᵀ); tr(Bᵀ Q ∂B) = Σ (Q B) ∘ ∂B.
    const Matrix dAP = dA * P;
    (*grad)[i] =
        2.0 * Q.cwiseProduct(dAP.transpose()).sum() + 2.0 * (Q * s.B).cwiseProduct(dB).sum();
  }
  return J;
}

}  // namespace tmdfe::absorber
