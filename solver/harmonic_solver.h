#pragma once
/// \file Steady-state harmonic response q(t) = Re(Q e^{iωt}) of
/// \f$ M\ddot q + (C + \Omega G)\dot q + (K + iK_h) q = F e^{i\omega t} \f$:
/// a direct sparse solver (UMFPACK) and a modal-superposition solver with non-proportional
/// damping and residual-flexibility static correction or modal truncation augmentation.
/// Matrices in, vectors out.
#include <memory>
#include <string>

#include "common/types.h"
#include "solver/umfpack_solver.h"

namespace tmdfe::solver {

class CholmodSolver;

/// The matrices of \f$ D(\omega, \Omega) = K + iK_h - \omega^2 M + i\omega(C + \Omega G) \f$.
/// K, M symmetric; Kh symmetric (hysteretic: Σ ηₑKₑ); C symmetric viscous; G skew-symmetric
/// gyroscopic matrix per unit spin speed (rad/s). Empty (0×0) optional matrices (C, Kh, G)
/// mean zero. All n×n.
struct DynamicSystem {
  SparseMatrix K, M, C, Kh, G;
  Index n_dofs() const { return K.rows(); }
};

/// D(ω, Ω) assembled as a fresh sparse matrix (tests, diagnostics; the solvers reuse storage).
/// omega in rad/s, spin in rad/s.
ComplexSparse dynamic_stiffness(const DynamicSystem& sys, double omega, double spin);

/// Direct solve Q = D(ω,Ω)⁻¹ F for many right-hand-side columns. D's pattern (union of all
/// matrices plus the diagonal) is built once; its values are refilled per frequency without
/// reallocation, and UMFPACK's symbolic analysis is reused across the sweep.
class DirectHarmonicSolver {
 public:
  /// Copies the values it needs; sys may be destroyed afterwards.
  explicit DirectHarmonicSolver(const DynamicSystem& sys);
  ~DirectHarmonicSolver();
  DirectHarmonicSolver(const DirectHarmonicSolver&) = delete;
  DirectHarmonicSolver& operator=(const DirectHarmonicSolver&) = delete;

  /// Q = D(ω,Ω)⁻¹ F. omega, spin in rad/s; F is n × n_rhs (N), Q is resized (m).
  HarmonicStatus solve(double omega, double spin, const ComplexMatrix& F, ComplexMatrix& Q);
  /// D(ω, Ω) of the last solve (or refill()).
  const ComplexSparse& matrix() const { return d_; }
  /// Refills matrix() with D(ω, Ω) without factorising.
  void refill(double omega, double spin);
  /// UMFPACK's reciprocal pivot-ratio estimate of the last factorisation.
  double rcond() const { return lu_.rcond(); }
  Index n_dofs() const { return d_.rows(); }
  const UmfpackSolver& lu() const { return lu_; }

 private:
  /// One source matrix scattered into d_: d_.valuePtr()[pos[k]] += coefficient · value[k].
  struct Scatter {
    std::vector<Index> pos;
    std::vector<double> value;
  };
  Scatter k_, m_, c_, kh_, g_;
  ComplexSparse d_;
  UmfpackSolver lu_;
  bool analysed_ = false;
};

struct ModalHarmonicOptions {
  /// Optional ζᵢ per kept mode (size m, or empty): adds 2ζᵢωᵢ to the modal damping diagonal,
  /// in addition to the projected C. Augmentation vectors get none.
  Vector modal_damping_ratios;
  /// Residual-flexibility correction (K⁻¹ − ΦΛ⁻¹Φᵀ)F for the truncated modes, added after
  /// the reduced solve. Ignored when load_shapes is given (the basis then contains it).
  bool static_correction = true;
  /// Spatial load vectors S (n × p, or empty): e.g. unit vectors of the loaded DOFs, or the
  /// real and imaginary parts of a fixed load. When given, modal truncation augmentation
  /// replaces the additive static correction: the static residuals K⁻¹S − ΦΛ⁻¹ΦᵀS join the
  /// basis, so C, K_h and G couple the residual response too, and the response to a static
  /// load in span(S) is exact. Dashpot forces load the structure too: with strong discrete
  /// dashpots add the unit vectors of their DOFs to S, or their residual motion stays undamped.
  Matrix load_shapes;
};

/// Modal superposition with kept modes Φ (n × m, mass-normalised ΦᵀMΦ = I, ΦᵀKΦ = Λ):
/// \f$ [\Lambda - \omega^2 I + i\Phi^T K_h\Phi + i\omega(\Phi^T C\Phi + \mathrm{diag}(2\zeta_i
/// \omega_i) + \Omega\Phi^T G\Phi)]\,y = \Phi^T F,\quad Q = \Phi y + (K^{-1} - \Phi\Lambda^{-1}
/// \Phi^T)F \f$. Non-proportional damping is exact in the reduced space (a dense m×m complex
/// LU per frequency). The static correction needs K positive definite (factorised once by
/// CHOLMOD); for a free structure, rigid modes kept (λ ≈ 0), a complete basis (m = n: the
/// correction is identically zero), or options.static_correction = false it is off: see
/// static_correction_active() and static_correction_message().
///
/// With options.load_shapes = S: modal truncation augmentation (Dickens, Nakagawa &
/// Wittbrodt 1997, Comput. Struct. 62(6), MTA). R = K⁻¹S − ΦΛ⁻¹ΦᵀS is M-orthonormalised
/// against Φ and itself (classical Gram–Schmidt twice; a column whose remainder is below
/// 1e-10 of ‖K⁻¹sⱼ‖_M is dropped as dependent), V = [Φ R̃] (VᵀMV = I), and the same
/// equation is solved with Λ replaced by VᵀKV (no longer diagonal) and every other matrix
/// projected onto V; Q = V y, no additive correction. Needs K positive definite and no
/// rigid mode kept; otherwise plain truncation (see augmentation_message()).
class ModalHarmonicSolver {
 public:
  ModalHarmonicSolver(const DynamicSystem& sys, const Matrix& modes, const Vector& eigenvalues,
                      const ModalHarmonicOptions& options = {});
  ~ModalHarmonicSolver();
  ModalHarmonicSolver(const ModalHarmonicSolver&) = delete;
  ModalHarmonicSolver& operator=(const ModalHarmonicSolver&) = delete;

  /// Q ≈ D(ω,Ω)⁻¹ F. omega, spin in rad/s; F is n × n_rhs. Returns singular when the
  /// reduced matrix is singular at working precision.
  HarmonicStatus solve(double omega, double spin, const ComplexMatrix& F, ComplexMatrix& Q);

  bool static_correction_active() const { return correction_active_; }
  /// Why the correction is off ("" when active).
  const std::string& static_correction_message() const { return correction_message_; }
  /// True when the basis was augmented from options.load_shapes (K factorised); the number
  /// of vectors kept may still be 0 when S adds nothing to span(Φ), e.g. a complete basis.
  bool augmented() const { return augmented_; }
  /// Columns of R̃ kept in the basis (≤ p).
  Index n_augmentation_vectors() const { return n_basis() - n_modes(); }
  /// Why augmentation is off, or how many load shapes were dropped ("" when none).
  const std::string& augmentation_message() const { return augmentation_message_; }
  Index n_modes() const { return static_cast<Index>(lambda_.size()); }
  /// Size of the reduced system: modes plus augmentation vectors.
  Index n_basis() const { return static_cast<Index>(basis_.cols()); }
  Index n_dofs() const { return static_cast<Index>(basis_.rows()); }

 private:
  /// R̃: the static residuals of the load shapes, M-orthonormal to Φ and each other, with
  /// dependent columns dropped (n × p'). Needs k_factor_.
  Matrix augmentation_vectors(const SparseMatrix& M, const Matrix& shapes) const;

  Matrix basis_;  ///< V = [Φ R̃], M-orthonormal; Φ alone without augmentation
  Vector lambda_;
  Matrix k_r_;   ///< VᵀKV (diag Λ on the Φ block)
  Matrix c_r_;   ///< VᵀCV + diag(2ζᵢωᵢ) on the Φ block
  Matrix kh_r_;  ///< VᵀK_hV
  Matrix g_r_;   ///< VᵀGV
  bool has_kh_ = false, has_g_ = false;
  std::unique_ptr<CholmodSolver> k_factor_;
  bool correction_active_ = false;
  std::string correction_message_;
  bool augmented_ = false;
  std::string augmentation_message_;
  ComplexMatrix cached_f_;           ///< the F whose correction is cached
  ComplexMatrix cached_correction_;  ///< (K⁻¹ − ΦΛ⁻¹Φᵀ)F: frequency-independent
  ComplexMatrix d_r_;                ///< reduced dynamic stiffness workspace
};

}  // namespace tmdfe::solver
