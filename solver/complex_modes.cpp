#include "solver/complex_modes.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <sstream>
#include <utility>

#include "common/error.h"
#include "solver/modal_sensitivity.h"

namespace tmdfe::solver {

namespace {

bool present(const SparseMatrix& a) { return a.rows() > 0 && a.cols() > 0; }

Matrix project(const SparseMatrix& a, const Matrix& phi) {
  const Matrix a_phi = a * phi;
  return phi.transpose() * a_phi;
}

/// MAC of two complex vectors: |aᴴb|² / (|a|²|b|²).
double mac(const ComplexVector& a, const ComplexVector& b) {
  const double den = a.squaredNorm() * b.squaredNorm();
  return den > 0.0 ? std::norm(a.dot(b)) / den : 0.0;
}

bool oscillatory(const ComplexMode& m) { return m.frequency_hz > 0.0; }

}  // namespace

/// Reduced matrices and whirl components, projected once and reused over spin speeds.
struct ComplexModeSolver::Data {
  ComplexMatrix k;  ///< Λ + i·ΦᵀK_hΦ
  Matrix c;         ///< ΦᵀCΦ + diag(2ζω)
  Matrix g;         ///< ΦᵀGΦ (empty when G absent)
  Vector w;         ///< balancing scale √λᵢ (floored)
  bool judge_whirl = false;
  double tolerance = 0.0, min_size = 0.0;
  std::vector<std::pair<Vector, Vector>> planes;  ///< Φᵀa, Φᵀb per whirl plane
};

ComplexModeSolver::ComplexModeSolver(const DynamicSystem& sys, const Matrix& phi,
                                     const Vector& lambda, const WhirlOptions* whirl,
                                     const Vector& zeta)
    : d_(std::make_unique<Data>()) {
  const Index n = sys.K.rows();
  const Index m = static_cast<Index>(lambda.size());
  TMDFE_ASSERT(phi.rows() == n && phi.cols() == m && m > 0);
  TMDFE_ASSERT(zeta.size() == 0 || zeta.size() == m);
  Data& r = *d_;
  r.k = lambda.cast<Complex>().asDiagonal();
  if (present(sys.Kh)) r.k += Complex(0.0, 1.0) * project(sys.Kh, phi).cast<Complex>();
  r.c = present(sys.C) ? project(sys.C, phi) : Matrix::Zero(m, m);
  for (Index i = 0; i < zeta.size(); ++i) {
    r.c(i, i) += 2.0 * zeta[i] * std::sqrt(std::max(lambda[i], 0.0));
  }
  if (present(sys.G)) r.g = project(sys.G, phi);
  const double lambda_max = lambda.cwiseAbs().maxCoeff();
  const double floor = lambda_max > 0.0 ? 1e-12 * lambda_max : 1.0;
  r.w = lambda.cwiseMax(floor).cwiseSqrt();
  if (whirl == nullptr) return;
  r.judge_whirl = true;
  r.tolerance = whirl->tolerance;
  r.min_size = whirl->min_size;
  if (whirl->planes.empty()) {
    TMDFE_ASSERT(whirl->dof_a >= 0 && whirl->dof_a < n);
    TMDFE_ASSERT(whirl->dof_b >= 0 && whirl->dof_b < n);
    r.planes.emplace_back(phi.row(whirl->dof_a).transpose(), phi.row(whirl->dof_b).transpose());
  }
  for (const WhirlPlane& p : whirl->planes) {
    TMDFE_ASSERT(p.a.size() == n && p.b.size() == n);
    r.planes.emplace_back(phi.transpose() * p.a, phi.transpose() * p.b);
  }
}

ComplexModeSolver::~ComplexModeSolver() = default;
ComplexModeSolver::ComplexModeSolver(ComplexModeSolver&&) noexcept = default;
ComplexModeSolver& ComplexModeSolver::operator=(ComplexModeSolver&&) noexcept = default;

Index ComplexModeSolver::n_modes() const { return d_->k.rows(); }

std::vector<ComplexMode> ComplexModeSolver::solve(double spin) const {
  const Data& r = *d_;
  const Index m = r.k.rows();
  // z = [W y; ẏ] (a similarity transform of [y; ẏ], W = diag(√λ)):
  // ż = [[0, W], [−K_r W⁻¹, −D_r]] z, D_r = C_r + Ω G_r.
  ComplexMatrix a = ComplexMatrix::Zero(2 * m, 2 * m);
  a.topRightCorner(m, m) = r.w.cast<Complex>().asDiagonal();
  a.bottomLeftCorner(m, m) = -r.k * r.w.cwiseInverse().cast<Complex>().asDiagonal();
  a.bottomRightCorner(m, m) = -r.c.cast<Complex>();
  const bool gyro = r.g.size() > 0 && spin != 0.0;
  if (gyro) a.bottomRightCorner(m, m) -= spin * r.g.cast<Complex>();

  Eigen::ComplexEigenSolver<ComplexMatrix> es(a, /*computeEigenvectors=*/true);
  if (es.info() != Eigen::Success) {
    throw NumericalError("complex_modes: the state-space eigensolver did not converge");
  }
  const ComplexVector& s_all = es.eigenvalues();
  const double s_scale = s_all.cwiseAbs().maxCoeff();
  const double real_tol = 1e-9 * std::max(s_scale, 1e-300);
  const bool judge_whirl = r.judge_whirl && gyro;

  std::vector<ComplexMode> out;
  out.reserve(static_cast<size_t>(m));
  for (Index k = 0; k < 2 * m; ++k) {
    const Complex s = s_all[k];
    const bool is_real = std::abs(s.imag()) <= real_tol;
    if (!is_real && s.imag() < 0.0) continue;  // the conjugate partner
    ComplexMode mode;
    mode.s = s;
    mode.frequency_hz = is_real ? 0.0 : s.imag() / (2.0 * std::numbers::pi);
    mode.undamped_frequency_hz = std::abs(s) / (2.0 * std::numbers::pi);
    mode.damping_ratio = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 0.0;
    mode.modal_coordinates =
        r.w.cwiseInverse().cast<Complex>().asDiagonal() * es.eigenvectors().col(k).head(m);
    mode.modal_coordinates.normalize();
    mode.whirl = 0;
    if (judge_whirl && !is_real) {
      // Time average of q_a q̇_b − q_b q̇_a for q = Re(x e^{st}) is ∝ Im(s)·Im(x_a x̄_b):
      // positive when (q_a, q_b) turns from a towards b, i.e. positively about the spin axis.
      double sense = 0.0, size = 0.0;
      for (const auto& [pa, pb] : r.planes) {
        const Complex xa = pa.cast<Complex>().dot(mode.modal_coordinates);
        const Complex xb = pb.cast<Complex>().dot(mode.modal_coordinates);
        sense += (xa * std::conj(xb)).imag();
        size += std::norm(xa) + std::norm(xb);
      }
      if (size > r.min_size && size > 0.0 && std::abs(sense) > r.tolerance * 0.5 * size) {
        mode.whirl = (sense > 0.0) == (spin > 0.0) ? +1 : -1;
      }
    }
    out.push_back(std::move(mode));
  }
  std::sort(out.begin(), out.end(), [](const ComplexMode& x, const ComplexMode& y) {
    if (x.frequency_hz != y.frequency_hz) return x.frequency_hz < y.frequency_hz;
    return std::abs(x.s) < std::abs(y.s);
  });
  return out;
}

std::vector<ComplexMode> complex_modes(const DynamicSystem& sys, const Matrix& modes,
                                       const Vector& eigenvalues, double spin,
                                       const WhirlOptions* whirl,
                                       const Vector& modal_damping_ratios) {
  return ComplexModeSolver(sys, modes, eigenvalues, whirl, modal_damping_ratios).solve(spin);
}

CampbellTable campbell_table(const ComplexModeSolver& solver, const std::vector<double>& spins) {
  CampbellTable table;
  table.spins = spins;
  table.modes.reserve(spins.size());
  for (const double spin : spins) table.modes.push_back(solver.solve(spin));
  return table;
}

CampbellTable campbell_table(const DynamicSystem& sys, const Matrix& modes,
                             const Vector& eigenvalues, const std::vector<double>& spins,
                             const WhirlOptions* whirl, const Vector& modal_damping_ratios) {
  return campbell_table(ComplexModeSolver(sys, modes, eigenvalues, whirl, modal_damping_ratios),
                        spins);
}

namespace {

std::vector<ComplexMode> oscillatory_modes(const std::vector<ComplexMode>& all) {
  std::vector<ComplexMode> out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out), oscillatory);
  return out;
}

/// The MAC of a step of curve i from `prev` (the curves' modes at the earlier speed) to
/// `next`, summed over the curves whose earlier frequency repeats curve i's (capped at 1).
double step_mac(const std::vector<const ComplexMode*>& prev, std::size_t i,
                const ComplexMode& next) {
  constexpr double kRepeated = 1e-6;  // relative frequency gap of a repeated pair
  const double fi = prev[i]->frequency_hz;
  double sum = 0.0;
  for (const ComplexMode* p : prev) {
    if (std::abs(p->frequency_hz - fi) <= kRepeated * fi)
      sum += mac(p->modal_coordinates, next.modal_coordinates);
  }
  return std::min(sum, 1.0);
}

}  // namespace

CampbellCurves track_modes(const CampbellTable& table) {
  TMDFE_ASSERT(!table.spins.empty() && table.modes.size() == table.spins.size());
  CampbellCurves out;
  out.spins = table.spins;
  const std::vector<ComplexMode> first = oscillatory_modes(table.modes[0]);
  out.curves.resize(first.size());
  out.min_mac.assign(first.size(), 1.0);
  for (std::size_t i = 0; i < first.size(); ++i) out.curves[i].push_back(first[i]);
  for (std::size_t k = 1; k < table.spins.size(); ++k) {
    const std::vector<ComplexMode> now = oscillatory_modes(table.modes[k]);
    if (now.size() < first.size()) {
      std::ostringstream msg;
      msg << "Campbell tracking: " << now.size() << " oscillatory modes at spin " << table.spins[k]
          << " rad/s, but " << first.size() << " at " << table.spins[0]
          << " rad/s (a mode has become overdamped)";
      throw NumericalError(msg.str());
    }
    std::vector<const ComplexMode*> prev;
    Matrix macs(static_cast<Index>(first.size()), static_cast<Index>(now.size()));
    for (std::size_t i = 0; i < first.size(); ++i) {
      prev.push_back(&out.curves[i].back());
      for (std::size_t j = 0; j < now.size(); ++j) {
        macs(static_cast<Index>(i), static_cast<Index>(j)) =
            mac(prev[i]->modal_coordinates, now[j].modal_coordinates);
      }
    }
    const std::vector<Index> pick = pair_by_mac(macs);
    std::vector<ComplexMode> next;
    for (std::size_t i = 0; i < first.size(); ++i) {
      TMDFE_ASSERT(pick[i] >= 0);
      next.push_back(now[static_cast<std::size_t>(pick[i])]);
      out.min_mac[i] = std::min(out.min_mac[i], step_mac(prev, i, next.back()));
    }
    for (std::size_t i = 0; i < first.size(); ++i) out.curves[i].push_back(std::move(next[i]));
  }
  return out;
}

namespace {

/// One end of a bracket: spin (rad/s), g = Im(s) − order·Ω and the mode there.
struct Probe {
  double spin = 0, g = 0;
  ComplexMode mode;
};

/// The mode at `spin` that continues `ref` (largest MAC, at least 0.8); false if none does.
bool follow(const ComplexModeSolver& solver, double spin, const ComplexMode& ref,
            ComplexMode& out) {
  constexpr double kMinMac = 0.8;
  double best = -1.0;
  for (ComplexMode& m : solver.solve(spin)) {
    if (!oscillatory(m)) continue;
    const double v = mac(ref.modal_coordinates, m.modal_coordinates);
    if (v > best) best = v, out = std::move(m);
  }
  return best >= kMinMac;
}

/// Illinois regula falsi on g(Ω) = Im(s(Ω)) − order·Ω in the bracket [a, b] (g(a)·g(b) < 0),
/// the mode followed by MAC from the nearer end. False when the mode cannot be followed or
/// 100 steps do not converge.
bool refine(const ComplexModeSolver& solver, double order, Probe a, Probe b, Probe& root) {
  for (int it = 0; it < 100; ++it) {
    Probe c;
    c.spin = b.spin - b.g * (b.spin - a.spin) / (b.g - a.g);
    const ComplexMode& ref =
        std::abs(c.spin - a.spin) < std::abs(b.spin - c.spin) ? a.mode : b.mode;
    if (!follow(solver, c.spin, ref, c.mode)) return false;
    c.g = c.mode.s.imag() - order * c.spin;
    const double width = std::abs(b.spin - a.spin);
    if (c.g == 0.0 || width <= 1e-13 * std::max(std::abs(c.spin), 1e-300)) {
      root = std::move(c);
      return true;
    }
    if ((c.g > 0.0) != (b.g > 0.0)) {
      a = std::move(b);
    } else {
      a.g *= 0.5;  // Illinois: halve the retained end's value so it does not stall
    }
    b = std::move(c);
    if (std::abs(b.spin - a.spin) <= 1e-13 * std::max(std::abs(b.spin), 1e-300)) {
      root = std::move(b);
      return true;
    }
  }
  return false;
}

CampbellCrossing crossing_in(const CampbellCurves& cc, std::size_t i, std::size_t k, double order,
                             const ComplexModeSolver* solver) {
  const auto& curve = cc.curves[i];
  Probe a{cc.spins[k - 1], curve[k - 1].s.imag() - order * cc.spins[k - 1], curve[k - 1]};
  Probe b{cc.spins[k], curve[k].s.imag() - order * cc.spins[k], curve[k]};
  CampbellCrossing x;
  x.curve = static_cast<Index>(i);
  x.order = order;
  Probe root;
  if (b.g == 0.0) {
    root = b;
    x.refined = true;  // exactly on the grid speed
  } else if (solver != nullptr && refine(*solver, order, a, b, root)) {
    x.refined = true;
  } else {
    root.spin = a.spin + (b.spin - a.spin) * a.g / (a.g - b.g);
    root.mode = root.spin - a.spin < b.spin - root.spin ? a.mode : b.mode;
  }
  x.spin = root.spin;
  x.frequency_hz = order * root.spin / (2.0 * std::numbers::pi);
  x.damping_ratio = root.mode.damping_ratio;
  x.whirl = root.mode.whirl;
  return x;
}

}  // namespace

std::vector<CampbellCrossing> crossings(const CampbellCurves& cc, const std::vector<double>& orders,
                                        const ComplexModeSolver* solver) {
  std::vector<CampbellCrossing> out;
  for (const double order : orders) {
    TMDFE_ASSERT(order > 0.0);
    for (std::size_t i = 0; i < cc.curves.size(); ++i) {
      for (std::size_t k = 1; k < cc.spins.size(); ++k) {
        // A sign change in (spins[k−1], spins[k]]; a zero at spins[k−1] was counted before.
        const double ga = cc.curves[i][k - 1].s.imag() - order * cc.spins[k - 1];
        const double gb = cc.curves[i][k].s.imag() - order * cc.spins[k];
        if (ga == 0.0 || ((ga > 0.0) == (gb > 0.0) && gb != 0.0)) continue;
        out.push_back(crossing_in(cc, i, k, order, solver));
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const CampbellCrossing& x, const CampbellCrossing& y) {
    return x.spin != y.spin ? x.spin < y.spin : x.curve < y.curve;
  });
  return out;
}

}  // namespace tmdfe::solver
