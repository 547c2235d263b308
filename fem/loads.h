#pragma once
/// \file Global (unconstrained, 6 DOF per node) load vectors: gravity, shell pressure and
/// point loads, and harmonic loads resolved once and evaluated at any frequency. Take them to
/// the reduced space with Constraints::reduce_rhs.
#include <array>
#include <vector>

#include "common/types.h"
#include "fem/model.h"

namespace tmdfe::fem {

/// Body-force load of a uniform acceleration field: f = M r with r the rigid translation
/// u = `acceleration` at every node (m/s²; pass gravity itself, e.g. (0, 0, −9.81), to get
/// the weight). Consistent with M, so eccentric masses also give their moments. N, N·m.
Vector gravity_load(const SparseMatrix& M, const Vec3& acceleration);

/// Consistent load of a uniform pressure on each shell: `pressure[i]` (Pa) on
/// model.shells[i], acting along the element normal n (positive along +n; n follows the
/// counter-clockwise node order, see shell_frame). Size: model.shells.size().
Vector pressure_load(const Model& model, const std::vector<double>& pressure);

/// f(node) += load (Fx, Fy, Fz in N; Mx, My, Mz in N·m; global axes).
void add_point_load(Vector& f, Index node, const Vec6& load);

/// Harmonic loads Re{F(ω) e^{iωt}} on a model, resolved once (nodes, shell pressure vectors)
/// so that F(ω) costs a vector copy and a few node updates per frequency: a fixed part
/// (forces, moments, pressures), rotating unbalances m·e·Ω² (synchronous, Ω = ω) and
/// tabulated spectra interpolated in frequency. Phases in degrees.
class HarmonicLoads {
 public:
  explicit HarmonicLoads(Index n_dofs) : fixed_(Eigen::VectorXcd::Zero(n_dofs)) {}

  /// Force (N) and moment (N·m) phasors amplitude·e^{i·phase} at `node`, global components
  /// Fx Fy Fz Mx My Mz.
  void add_point(Index node, const Vec6& amplitude, const Vec6& phase_deg);
  /// A consistent load vector (full size, e.g. pressure_load) times e^{i·phase}.
  void add_vector(const Vector& load, double phase_deg);
  /// A rotating force m·e·Ω² at `node` in the plane normal to `axis` (unit vector), Ω = ω:
  /// F(t) = m e Ω² (u1 cos(Ωt + φ) + u2 sin(Ωt + φ)), u1 = global x projected normal to the
  /// axis (global y when the axis is along x), u2 = axis × u1. mass_eccentricity m·e in kg·m.
  void add_unbalance(Index node, double mass_eccentricity, double phase_deg, const Vec3& axis);
  /// A table of frequency (Hz, ascending) → Fx Fy Fz Mx My Mz at `node`, linearly
  /// interpolated, zero outside its range.
  void add_spectrum(Index node, std::vector<double> table_hz,
                    std::vector<std::array<Complex, 6>> values);

  /// The fixed part (forces, moments, pressures) as amplitudes at the running speed
  /// `omega_ref` of a machine whose excitation is synchronous unbalance: at(ω) scales it by
  /// (ω/omega_ref)². 0 (the default): the fixed part does not depend on ω.
  void scale_fixed_with_speed(double omega_ref) { reference_omega_ = omega_ref; }

  /// F(ω), full size (N, N·m); omega in rad/s.
  Eigen::VectorXcd at(double omega) const;
  /// Nodes of the point, unbalance and spectrum loads, in the order added (with repeats).
  const std::vector<Index>& point_nodes() const { return point_nodes_; }

 private:
  struct Unbalance {
    Index node;
    double mass_eccentricity, phase_deg;
    Vec3 u1, u2;
  };
  struct Spectrum {
    Index node;
    std::vector<double> table_hz;
    std::vector<std::array<Complex, 6>> values;
  };
  Eigen::VectorXcd fixed_;
  double reference_omega_ = 0;
  std::vector<Unbalance> unbalances_;
  std::vector<Spectrum> spectra_;
  std::vector<Index> point_nodes_;
};

}  // namespace tmdfe::fem
