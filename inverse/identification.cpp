#include "inverse/identification.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>

#include "common/error.h"
#include "common/format.h"

namespace tmdfe::inverse {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::string num(double v) { return format_number(v); }

std::string line_name(const std::vector<double>& frequency_hz, std::size_t j) {
  return "line " + std::to_string(j) + " (" + num(frequency_hz[j]) + " Hz)";
}

/// The SVD pieces of one weighted, scaled line A x = b, A = U Σ Vᴴ (m × n, m ≥ n), with
/// β = Uᴴ b and the squared norm of b outside range(A). Tikhonov's x_λ minimises
/// ‖A x − b‖² + λ²‖x‖²: x_λ = Σ fᵢ βᵢ/σᵢ vᵢ with filter factors fᵢ = σᵢ²/(σᵢ² + λ²).
struct LineSvd {
  Vector sigma;
  ComplexVector beta;
  double outside = 0;  ///< ‖b − U Uᴴ b‖²
  Index m = 0;

  /// ρ(λ) = ‖A x_λ − b‖² = Σ (1 − fᵢ)² |βᵢ|² + outside.
  double residual2(double lambda) const {
    double r = outside;
    for (Index i = 0; i < sigma.size(); ++i) {
      const double g = lambda * lambda / (sigma(i) * sigma(i) + lambda * lambda);
      r += g * g * std::norm(beta(i));
    }
    return r;
  }
  /// η(λ) = ‖x_λ‖² = Σ fᵢ² |βᵢ|² / σᵢ².
  double solution2(double lambda) const {
    double e = 0;
    for (Index i = 0; i < sigma.size(); ++i) {
      const double s2 = sigma(i) * sigma(i);
      e += s2 * std::norm(beta(i)) / ((s2 + lambda * lambda) * (s2 + lambda * lambda));
    }
    return e;
  }
  /// GCV(λ) = ρ(λ) / (m − Σ fᵢ)² (Golub, Heath & Wahba 1979,
  /// Technometrics 21(2)).
  double gcv(double lambda) const {
    double trace = static_cast<double>(m);
    for (Index i = 0; i < sigma.size(); ++i) {
      trace -= sigma(i) * sigma(i) / (sigma(i) * sigma(i) + lambda * lambda);
    }
    return residual2(lambda) / (trace * trace);
  }
  /// Signed curvature of the L-curve (½ log ρ, ½ log η) traversed with increasing λ; the
  /// corner (Hansen & O'Leary 1993, SIAM J. Sci. Comput. 14(6)) is its positive maximum.
  /// With η' = dη/dλ = −(4/λ) Σ fᵢ²(1 − fᵢ)|βᵢ|²/σᵢ² and ρ' = −λ²η' the second derivatives
  /// cancel: κ = 2ρη (λ²η'ρ + 2ληρ + λ⁴ηη') / (|η'| (λ⁴η² + ρ²)^{3/2}) (derived here and
  /// checked against finite differences of the curve).
  double l_curvature(double lambda) const {
    const double rho = residual2(lambda), eta = solution2(lambda);
    double deta = 0;
    for (Index i = 0; i < sigma.size(); ++i) {
      const double s2 = sigma(i) * sigma(i), f = s2 / (s2 + lambda * lambda);
      deta += f * f * (1.0 - f) * std::norm(beta(i)) / s2;
    }
    deta *= -4.0 / lambda;
    if (deta == 0.0 || rho == 0.0 || eta == 0.0) return 0.0;
    const double l2 = lambda * lambda;
    const double num = l2 * deta * rho + 2.0 * lambda * eta * rho + l2 * l2 * eta * deta;
    return 2.0 * rho * eta * num /
           (std::abs(deta) * std::pow(l2 * l2 * eta * eta + rho * rho, 1.5));
  }
};

/// Minimum of a unimodal-near-the-bracket function of t on [a, b] by golden-section search
/// (hand-written: a few lines, and no library here offers a scalar minimiser on doubles
/// short of NLopt's full machinery).
double golden_minimum(const std::function<double(double)>& fn, double a, double b) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = fn(c), fd = fn(d);
  for (int it = 0; it < 80 && (b - a) > 1e-10 * (1.0 + std::abs(a) + std::abs(b)); ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - r * (b - a), fc = fn(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + r * (b - a), fd = fn(d);
    }
  }
  return 0.5 * (a + b);
}

/// λ minimising `cost` over a logarithmic grid on [σ_min·1e-3, σ_max], refined by golden
/// section between the best point's neighbours. Returns 0 when the best grid point is the
/// lowest (λ ≤ 1e-3 σ_min: every filter factor within 1e-6 of 1, i.e. no regularisation).
double choose_lambda(const LineSvd& s, const std::function<double(double)>& cost) {
  const double lo = std::log(s.sigma(s.sigma.size() - 1) * 1e-3), hi = std::log(s.sigma(0));
  constexpr int kGrid = 161;
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kGrid; ++k) {
    const double c = cost(std::exp(lo + (hi - lo) * k / (kGrid - 1)));
    if (c < best_cost) best_cost = c, best = k;
  }
  if (best == 0) return 0.0;
  const double step = (hi - lo) / (kGrid - 1);
  const double t0 = lo + step * (best - 1), t1 = lo + step * std::min(best + 1, kGrid - 1);
  return std::exp(golden_minimum([&](double t) { return cost(std::exp(t)); }, t0, t1));
}

void check_finite(const ComplexMatrix& a, const std::string& what) {
  if (!a.allFinite()) throw InputError("force identification: " + what + " has non-finite entries");
}

const std::string kNeedChannels =
    "identification needs at least as many independent channels as unknown inputs (forces "
    "and moments on a rigid body: ≥ 6, e.g. three triaxial sensors not on one line)";

/// Refuses spectra whose line counts or matrix sizes disagree, or that are not finite.
void check_spectra(const std::vector<double>& frequency_hz,
                   const std::vector<ComplexMatrix>& receptances, const ComplexMatrix& responses) {
  const Index n_lines = static_cast<Index>(frequency_hz.size());
  if (static_cast<Index>(receptances.size()) != n_lines || responses.cols() != n_lines ||
      n_lines == 0) {
    throw InputError("force identification: " + std::to_string(frequency_hz.size()) +
                     " frequencies, " + std::to_string(receptances.size()) +
                     " receptance matrices and " + std::to_string(responses.cols()) +
                     " response columns; expected the same number of lines (≥ 1) for each");
  }
  const Index m = static_cast<Index>(receptances[0].rows());
  const Index n = static_cast<Index>(receptances[0].cols());
  if (responses.rows() != m || n == 0) {
    throw InputError("force identification: the responses have " +
                     std::to_string(responses.rows()) + " channels, the receptance " +
                     std::to_string(m) + " rows and " + std::to_string(n) +
                     " inputs; expected equal channel counts and at least one input");
  }
  for (Index j = 0; j < n_lines; ++j) {
    if (receptances[j].rows() != m || receptances[j].cols() != n) {
      throw InputError("force identification: the receptance at " + line_name(frequency_hz, j) +
                       " is " + std::to_string(receptances[j].rows()) + " × " +
                       std::to_string(receptances[j].cols()) + "; expected " + std::to_string(m) +
                       " × " + std::to_string(n) + " as on line 0");
    }
    check_finite(receptances[j], "the receptance at " + line_name(frequency_hz, j));
  }
  check_finite(responses, "the responses");
}

/// `given` (or all 1 when empty) after checking it has one finite entry > 0 per `per`.
Vector positive_entries(const Vector& given, Index size, const std::string& name,
                        const std::string& noun, const std::string& per) {
  if (given.size() == 0) return Vector::Ones(size);
  if (given.size() != size || !(given.array() > 0).all() || !given.allFinite()) {
    throw InputError("force identification: " + name + " has " + std::to_string(given.size()) +
                     " entries; expected one finite " + noun + " > 0 per " + per + " (" +
                     std::to_string(size) + ")");
  }
  return given;
}

/// The Tikhonov λ of one line (n inputs) by the options' method, and how the line is solved.
double line_lambda(const LineSvd& s, Index n, const IdentificationOptions& options,
                   LineReport& rep) {
  if (s.m == n && rep.condition < options.square_condition_limit) {
    rep.solve = LineSolve::exact;
    return 0;
  }
  double lambda = 0;
  switch (options.method) {
    case Regularisation::none:
      break;
    case Regularisation::fixed:
      lambda = options.lambda;
      break;
    case Regularisation::gcv:
      // GCV needs redundant channels: for m = n both ρ and (m − Σ fᵢ)² vanish like λ⁴ as
      // λ → 0 and GCV tends to a constant, so it cannot tell noise from signal. A
      // square line takes the L-curve corner instead.
      if (s.m > n) {
        lambda = choose_lambda(s, [&s](double l) { return s.gcv(l); });
        break;
      }
      [[fallthrough]];
    case Regularisation::l_curve:
      lambda = choose_lambda(s, [&s](double l) { return -s.l_curvature(l); });
      break;
  }
  rep.solve = lambda > 0 ? LineSolve::regularised : LineSolve::least_squares;
  return lambda;
}

/// x of one weighted, scaled line A x = b (n inputs), filling rep. Throws InputError when
/// the line has fewer independent channels than inputs.
ComplexVector solve_line(const ComplexMatrix& a, const ComplexVector& b, Index n,
                         const IdentificationOptions& options, const std::string& where,
                         LineReport& rep) {
  const Index m = a.rows();
  const Eigen::JacobiSVD<ComplexMatrix> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  LineSvd s;
  s.sigma = svd.singularValues();
  s.m = m;
  s.beta = svd.matrixU().adjoint() * b;
  s.outside = (b - svd.matrixU() * s.beta).squaredNorm();

  rep.response_norm = b.norm();
  const double smax = s.sigma(0);
  rep.rank = static_cast<Index>((s.sigma.array() > options.rank_tolerance * smax).count());
  if (smax == 0.0 || rep.rank < n) {
    throw InputError("force identification at " + where + ": " + std::to_string(m) +
                     " channels give only " + std::to_string(rep.rank) +
                     " independent responses for " + std::to_string(n) +
                     " unknown inputs (singular values below " + num(options.rank_tolerance) +
                     "·σ_max count as dependent); " + kNeedChannels);
  }
  rep.condition = smax / s.sigma(n - 1);
  const double lambda = line_lambda(s, n, options, rep);
  rep.lambda = lambda;

  ComplexVector x = ComplexVector::Zero(n);
  for (Index i = 0; i < n; ++i) {
    const double s2 = s.sigma(i) * s.sigma(i);
    x += (s.sigma(i) / (s2 + lambda * lambda) * s.beta(i)) * svd.matrixV().col(i);
  }
  rep.residual_norm = (a * x - b).norm();
  return x;
}

}  // namespace

const char* to_string(Regularisation method) {
  switch (method) {
    case Regularisation::gcv:
      return "gcv";
    case Regularisation::l_curve:
      return "l_curve";
    case Regularisation::fixed:
      return "fixed";
    case Regularisation::none:
      return "none";
  }
  return "?";
}

std::vector<ComplexMatrix> receptance(const solver::DynamicSystem& sys, const Matrix& sensors,
                                      const Matrix& input_shapes,
                                      const std::vector<double>& frequency_hz, double spin) {
  const Index n = sys.n_dofs();
  if (sensors.cols() != n || input_shapes.rows() != n) {
    throw InputError("force identification: the sensor matrix has " +
                     std::to_string(sensors.cols()) + " columns and the input shapes " +
                     std::to_string(input_shapes.rows()) +
                     " rows; expected both = n_dofs = " + std::to_string(n));
  }
  solver::DirectHarmonicSolver direct(sys);
  const ComplexMatrix b = input_shapes.cast<Complex>();
  const ComplexMatrix s = sensors.cast<Complex>();
  std::vector<ComplexMatrix> h;
  h.reserve(frequency_hz.size());
  ComplexMatrix q;
  for (std::size_t j = 0; j < frequency_hz.size(); ++j) {
    const solver::HarmonicStatus st = direct.solve(kTwoPi * frequency_hz[j], spin, b, q);
    if (st != solver::HarmonicStatus::success) {
      throw NumericalError("force identification: the dynamic stiffness D(ω) is " +
                           std::string(solver::to_string(st)) + " at " +
                           line_name(frequency_hz, j) +
                           "; an undamped structure at a natural frequency has no receptance");
    }
    h.push_back(s * q);
  }
  return h;
}

ComplexMatrix loads_from_motion(const solver::DynamicSystem& sys,
                                const std::vector<double>& frequency_hz,
                                const ComplexMatrix& motions, double spin) {
  if (motions.rows() != sys.n_dofs() || motions.cols() != static_cast<Index>(frequency_hz.size())) {
    throw InputError("force identification: motions are " + std::to_string(motions.rows()) + " × " +
                     std::to_string(motions.cols()) + "; expected n_dofs × n_lines = " +
                     std::to_string(sys.n_dofs()) + " × " + std::to_string(frequency_hz.size()));
  }
  ComplexMatrix f(motions.rows(), motions.cols());
  for (std::size_t j = 0; j < frequency_hz.size(); ++j) {
    // f = D(ω) q, the study's Eq. 29
    const Index c = static_cast<Index>(j);
    f.col(c) = solver::dynamic_stiffness(sys, kTwoPi * frequency_hz[j], spin) * motions.col(c);
  }
  return f;
}

LoadSpectrum identify(const std::vector<double>& frequency_hz,
                      const std::vector<ComplexMatrix>& receptances, const ComplexMatrix& responses,
                      const IdentificationOptions& options) {
  check_spectra(frequency_hz, receptances, responses);
  const Index n_lines = static_cast<Index>(frequency_hz.size());
  const Index m = static_cast<Index>(receptances[0].rows());
  const Index n = static_cast<Index>(receptances[0].cols());
  const Vector w =
      positive_entries(options.channel_weights, m, "channel_weights", "weight", "channel");
  const Vector scale = positive_entries(options.input_scales, n, "input_scales", "scale", "input");
  if (options.method == Regularisation::fixed && !(options.lambda >= 0)) {
    throw InputError("force identification: lambda = " + num(options.lambda) +
                     "; expected ≥ 0 for fixed regularisation");
  }
  if (m < n) {
    throw InputError("force identification: " + std::to_string(m) + " channels for " +
                     std::to_string(n) + " unknown inputs: the problem is under-determined; " +
                     kNeedChannels);
  }

  LoadSpectrum out;
  out.frequency_hz = frequency_hz;
  out.inputs.resize(n, n_lines);
  out.lines.resize(static_cast<std::size_t>(n_lines));
  for (Index j = 0; j < n_lines; ++j) {
    // A = W H S, b = W y; f = S x
    const ComplexMatrix a = w.asDiagonal() * receptances[j] * scale.asDiagonal();
    const ComplexVector b = w.asDiagonal() * responses.col(j);
    LineReport& rep = out.lines[static_cast<std::size_t>(j)];
    rep.frequency_hz = frequency_hz[static_cast<std::size_t>(j)];
    const ComplexVector x = solve_line(a, b, n, options, line_name(frequency_hz, j), rep);
    out.inputs.col(j) = scale.asDiagonal() * x;
  }
  return out;
}

ComplexMatrix dof_loads(const LoadSpectrum& spectrum, const Matrix& input_shapes) {
  if (input_shapes.cols() != spectrum.n_inputs()) {
    throw InputError("force identification: " + std::to_string(input_shapes.cols()) +
                     " input shapes for " + std::to_string(spectrum.n_inputs()) +
                     " identified inputs; expected one shape per input");
  }
  return input_shapes.cast<Complex>() * spectrum.inputs;
}

std::vector<Tone> dominant_tones(const LoadSpectrum& spectrum, const ToneOptions& options) {
  std::vector<Tone> tones;
  const Index n_lines = spectrum.n_lines();
  const std::vector<double>& f = spectrum.frequency_hz;
  for (Index i = 0; i < spectrum.n_inputs(); ++i) {
    const Vector amp = spectrum.inputs.row(i).cwiseAbs().transpose();
    const double floor = std::max(options.threshold, options.relative_threshold * amp.maxCoeff());
    std::vector<Tone> found;
    for (Index j = 0; j < n_lines; ++j) {
      const bool left = j == 0 || amp(j) >= amp(j - 1);
      const bool right = j == n_lines - 1 || amp(j) > amp(j + 1);
      if (!left || !right || amp(j) < floor || amp(j) == 0.0) continue;
      Tone t{i, j, f[static_cast<std::size_t>(j)], amp(j), std::arg(spectrum.inputs(i, j))};
      if (options.interpolate && j > 0 && j < n_lines - 1) {
        // Vertex of the parabola through (f_{j−1}, a_{j−1}), (f_j, a_j), (f_{j+1}, a_{j+1}).
        const double x0 = f[static_cast<std::size_t>(j - 1)] - t.frequency_hz;
        const double x2 = f[static_cast<std::size_t>(j + 1)] - t.frequency_hz;
        const double d0 = amp(j - 1) - amp(j), d2 = amp(j + 1) - amp(j);
        // p(x) = a_j + c1 x + c2 x² with p(x0) − a_j = d0, p(x2) − a_j = d2
        const double c2 = (d0 / x0 - d2 / x2) / (x0 - x2);
        const double c1 = d0 / x0 - c2 * x0;
        if (c2 < 0) {
          const double xv = -c1 / (2 * c2);
          t.frequency_hz += xv;
          t.amplitude += c1 * xv + c2 * xv * xv;
        }
      }
      found.push_back(t);
    }
    std::sort(found.begin(), found.end(),
              [](const Tone& a, const Tone& b) { return a.amplitude > b.amplitude; });
    tones.insert(tones.end(), found.begin(), found.end());
  }
  return tones;
}

}  // namespace tmdfe::inverse
