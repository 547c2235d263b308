#pragma once
/// \file Frequency grids for harmonic sweeps: linear or logarithmic, refined around resonances.
#include <vector>

namespace tmdfe::solver {

/// Frequencies (Hz) in [f_min, f_max], sorted ascending, unique (relative 1e-12): n points
/// spaced linearly (log = false) or geometrically (log = true, needs f_min > 0); plus, for
/// each resonance fᵢ inside the band, points_per_resonance points fᵢ·(1 + k·zeta_est) with k
/// evenly spaced in [−3, 3] (k = −3..3 in unit steps for 7 points; just fᵢ for 1 point) —
/// the half-power band is fᵢ(1 ± ζ). Points falling outside the band are dropped.
/// Throws InputError for n < 1, f_max < f_min, f_min < 0 (≤ 0 with log), zeta_est < 0, or
/// points_per_resonance < 0.
std::vector<double> frequency_grid(double f_min, double f_max, int n, bool log,
                                   const std::vector<double>& resonances_hz = {},
                                   int points_per_resonance = 0, double zeta_est = 0.02);

}  // namespace tmdfe::solver
