#pragma once
/// \file Closed-form tuned-mass-damper optima for an undamped SDOF primary (start designs
/// for the optimiser; see /work/shared/reference/benchmarks.md). Damping convention: the
/// absorber's own ratio ζ_a = c / (2 m ω_a), ω_a = √(k/m).
#include <cmath>

namespace tmdfe::absorber {

/// Absorber stiffness k (N/m) and damping c (N·s/m).
struct AbsorberTuning {
  double k = 0;
  double c = 0;
};

/// Absorber of mass m (kg) with tuning f = ω_a/ω₁ and damping ratio ζ_a (ω₁ in rad/s).
inline AbsorberTuning tuning(double m, double omega_primary, double f, double zeta_a) {
  const double wa = f * omega_primary;
  return {m * wa * wa, 2.0 * zeta_a * m * wa};
}

/// Den Hartog's H∞ optimum (harmonic force on the primary, minimise the peak of |x₁|):
/// f = 1/(1+μ), ζ_a = √(3μ / (8(1+μ))). μ = m/M.
inline AbsorberTuning den_hartog(double m, double mu, double omega_primary) {
  return tuning(m, omega_primary, 1.0 / (1.0 + mu), std::sqrt(3.0 * mu / (8.0 * (1.0 + mu))));
}

/// Warburton's H2 optimum (white-noise force on the primary, minimise E[x₁²]), Warburton
/// 1982: f = √(1 + μ/2)/(1+μ), ζ_a = √(μ(1 + 3μ/4) / (4(1+μ)(1 + μ/2))).
inline AbsorberTuning warburton(double m, double mu, double omega_primary) {
  return tuning(m, omega_primary, std::sqrt(1.0 + mu / 2.0) / (1.0 + mu),
                std::sqrt(mu * (1.0 + 0.75 * mu) / (4.0 * (1.0 + mu) * (1.0 + mu / 2.0))));
}

}  // namespace tmdfe::absorber
