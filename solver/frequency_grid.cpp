#include "solver/frequency_grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace tmdfe::solver {

std::vector<double> frequency_grid(double f_min, double f_max, int n, bool log,
                                   const std::vector<double>& resonances_hz,
                                   int points_per_resonance, double zeta_est) {
  const auto fail = [](const std::string& what) { throw InputError("frequency grid: " + what); };
  if (!(std::isfinite(f_min) && std::isfinite(f_max))) fail("band limits must be finite");
  if (n < 1) fail("n = " + std::to_string(n) + "; expected at least 1 point");
  if (f_min < 0.0) fail("f_min = " + std::to_string(f_min) + " Hz; expected ≥ 0");
  if (log && f_min <= 0.0) fail("f_min = 0 Hz with log spacing; expected f_min > 0");
  if (f_max < f_min)
    fail("f_max < f_min (" + std::to_string(f_max) + " < " + std::to_string(f_min) + " Hz)");
  if (points_per_resonance < 0) fail("points_per_resonance < 0");
  if (!(zeta_est >= 0.0)) fail("zeta_est = " + std::to_string(zeta_est) + "; expected ≥ 0");

  std::vector<double> f;
  f.reserve(static_cast<size_t>(n) +
            resonances_hz.size() * static_cast<size_t>(points_per_resonance));
  if (n == 1) {
    f.push_back(f_min);
  } else {
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / (n - 1);
      f.push_back(log ? f_min * std::pow(f_max / f_min, t) : f_min + t * (f_max - f_min));
    }
    f.back() = f_max;  // exact end point despite rounding
  }
  for (const double fr : resonances_hz) {
    if (!(fr >= f_min && fr <= f_max)) continue;
    for (int j = 0; j < points_per_resonance; ++j) {
      const double k =
          points_per_resonance == 1 ? 0.0 : -3.0 + 6.0 * j / (points_per_resonance - 1);
      const double fk = fr * (1.0 + k * zeta_est);
      if (fk >= f_min && fk <= f_max) f.push_back(fk);
    }
  }
  std::sort(f.begin(), f.end());
  const double scale = std::max(std::abs(f_max), 1e-300);
  f.erase(std::unique(f.begin(), f.end(),
                      [scale](double a, double b) { return std::abs(b - a) <= 1e-12 * scale; }),
          f.end());
  return f;
}

}  // namespace tmdfe::solver
