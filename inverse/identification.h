#pragma once
/// \file Force identification: the excitation forces on a structure recovered from measured
/// complex response spectra through its known dynamics (the study's Eq. 29/35,
/// f(ω) = D(ω) q(ω)). Per frequency line ω the measured responses y (n_channels) and the
/// receptance H(ω) = S D(ω)⁻¹ B (n_channels × n_inputs: sensor responses per unit input)
/// give the input vector f by y = H f: an exact solve when H is square and well conditioned,
/// otherwise least squares with Tikhonov regularisation chosen per line by generalised
/// cross-validation (GCV) or the L-curve corner. Matrices and spectra in, spectra out: no
/// case file, no FFT (the caller brings complex spectra at frequency lines).
///
/// Conventions: complex amplitudes, q(t) = Re(Q e^{iωt}); frequencies in Hz; inputs in SI
/// (N for forces, N·m for moments), responses in the sensors' units (m for displacements).
#include <string>
#include <vector>

#include "common/types.h"
#include "solver/harmonic_solver.h"

namespace tmdfe::inverse {

using solver::ComplexMatrix;
using solver::ComplexVector;

/// Receptance H(ω) = S D(ω)⁻¹ B at each frequency line, by the direct harmonic solver (one
/// factorisation per line, n_inputs right-hand sides).
/// \param sys          the structure (constraints already applied), n_dofs
/// \param sensors      S, n_channels × n_dofs: each row a linear combination of DOFs, e.g. a
///                     point's displacement on a rigid body [I, −skew(x_p − x_ref)] q_body
/// \param input_shapes B, n_dofs × n_inputs: the DOF load of a unit input (N or N·m)
/// \param frequency_hz the lines (Hz), each > 0 unless D(0) = K is regular
/// \param spin         rotor spin speed Ω (rad/s) for the gyroscopic term
/// \return one n_channels × n_inputs matrix per line (response units per N or per N·m).
/// Throws InputError on inconsistent sizes, NumericalError when D(ω) is singular at a line.
std::vector<ComplexMatrix> receptance(const solver::DynamicSystem& sys, const Matrix& sensors,
                                      const Matrix& input_shapes,
                                      const std::vector<double>& frequency_hz, double spin = 0);

/// The study's route (Eq. 29/35) when every DOF's motion is known, e.g. the 6 motions of a
/// rigid body on mounts to ground: the DOF loads D(ω) q at each line (exact, square).
/// \param motions n_dofs × n_lines complex amplitudes (m, rad); column j at frequency_hz[j]
/// \return n_dofs × n_lines loads (N, N·m): for a rigid body whose reduced DOFs are its
/// reference node's ux..rz, these are the forces and moments at the reference point.
ComplexMatrix loads_from_motion(const solver::DynamicSystem& sys,
                                const std::vector<double>& frequency_hz,
                                const ComplexMatrix& motions, double spin = 0);

enum class Regularisation {
  /// λ minimising the GCV function ‖r_λ‖² / (m − Σ fᵢ)² (Golub, Heath & Wahba 1979). GCV
  /// is degenerate without redundant channels: a square line (m = n) takes the L-curve.
  gcv,
  l_curve,  ///< λ at the maximum curvature of (log‖r_λ‖, log‖x_λ‖) (Hansen & O'Leary 1993)
  fixed,    ///< IdentificationOptions::lambda on every line not solved exactly
  none,     ///< plain (weighted) least squares, λ = 0
};

/// "gcv", "l_curve", "fixed", "none".
const char* to_string(Regularisation method);

struct IdentificationOptions {
  Regularisation method = Regularisation::gcv;
  /// λ for Regularisation::fixed, in the units of the weighted, scaled H's singular values.
  double lambda = 0;
  /// Per-channel weights wᵢ (size n_channels, or empty = all 1): rows of H and y are scaled
  /// by wᵢ, so wᵢ = 1/σᵢ for channel noise standard deviations σᵢ (a whitening weight).
  Vector channel_weights;
  /// Per-input scales sⱼ (size n_inputs, or empty = all 1): the solve works on x = f / s, so
  /// the penalty λ²‖x‖² weighs forces (N) and moments (N·m) by their typical sizes.
  Vector input_scales;
  /// A singular value below rank_tolerance · σ_max is no independent channel.
  double rank_tolerance = 1e-9;
  /// A square line whose condition number σ_max/σ_min is below this is solved exactly
  /// (λ = 0) whatever the method; above it, it is regularised like an over-determined one.
  double square_condition_limit = 1e6;
};

/// How one line was solved.
enum class LineSolve {
  exact,          ///< square, well conditioned: f = H⁻¹ y
  least_squares,  ///< λ = 0 (Regularisation::none, or GCV/L-curve chose no regularisation)
  regularised,    ///< Tikhonov with λ > 0
};

/// Per-line diagnostics.
struct LineReport {
  double frequency_hz = 0;
  LineSolve solve = LineSolve::exact;
  Index rank = 0;            ///< numerical rank of the weighted H
  double condition = 0;      ///< σ_max / σ_min of the weighted, scaled H
  double lambda = 0;         ///< the Tikhonov parameter used (0: none)
  double residual_norm = 0;  ///< ‖W(H f − y)‖ (weighted response units)
  double response_norm = 0;  ///< ‖W y‖, to judge the residual against
};

/// Identified inputs at frequency lines.
struct LoadSpectrum {
  std::vector<double> frequency_hz;  ///< n_lines (Hz)
  ComplexMatrix inputs;              ///< n_inputs × n_lines complex amplitudes (N, N·m)
  std::vector<LineReport> lines;     ///< n_lines
  Index n_inputs() const { return static_cast<Index>(inputs.rows()); }
  Index n_lines() const { return static_cast<Index>(inputs.cols()); }
};

/// Identifies the inputs at every line from y = H f (see the file comment).
/// \param frequency_hz n_lines (Hz; only reported)
/// \param receptances  n_lines matrices H, each n_channels × n_inputs (e.g. from receptance())
/// \param responses    n_channels × n_lines measured complex spectra Y
/// Throws InputError on inconsistent sizes, non-finite data, or an under-determined line
/// (fewer independent channels than inputs: the message names the counts).
LoadSpectrum identify(const std::vector<double>& frequency_hz,
                      const std::vector<ComplexMatrix>& receptances, const ComplexMatrix& responses,
                      const IdentificationOptions& options = {});

/// The DOF loads of an identified spectrum: B · inputs, n_dofs × n_lines, column j the
/// right-hand side for solver::DirectHarmonicSolver::solve at ω = 2π frequency_hz[j].
ComplexMatrix dof_loads(const LoadSpectrum& spectrum, const Matrix& input_shapes);

/// A dominant tone of one input.
struct Tone {
  Index input = 0;          ///< input (row of LoadSpectrum::inputs)
  Index line = 0;           ///< the peak line
  double frequency_hz = 0;  ///< the peak line's frequency, or the interpolated one
  double amplitude = 0;     ///< |f| (N or N·m), interpolated when asked
  double phase = 0;         ///< arg f at the peak line (rad), f(t) = amplitude·cos(ωt + phase)
};

struct ToneOptions {
  /// A peak counts when |f| ≥ threshold (N or N·m) ...
  double threshold = 0;
  /// ... and |f| ≥ relative_threshold · max over lines of that input's |f|.
  double relative_threshold = 0.1;
  /// Parabolic interpolation of |f| through the peak line and its two neighbours: the
  /// vertex gives frequency and amplitude (exact for a parabolic peak; for a windowed FFT
  /// peak the window's own correction belongs to the caller). Off: the peak line's values.
  bool interpolate = false;
};

/// Local maxima of |f| over the lines, per input, above both thresholds; sorted by input,
/// then by decreasing amplitude. A maximum on the first or last line counts too (never
/// interpolated).
std::vector<Tone> dominant_tones(const LoadSpectrum& spectrum, const ToneOptions& options = {});

}  // namespace tmdfe::inverse
