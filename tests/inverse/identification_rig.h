#pragma once
/// \file The study's rig for the force-identification tests, built in code as the study
/// layer builds cases/pump_on_mounts.yaml: a 65 kg rigid body (reference node at its CG,
/// inertia 2.32, 2.32, 0.73 kg·m²) on four mounts to ground at (±0.15, ±0.15, 0) with
/// k = (1.0e5, 2.375e5, 2.375e5) N/m and c = (89, 181.25, 169.25) N·s/m each. Sensor points
/// are rigid-link slaves of the body; constraints eliminate them, leaving the body's 6 DOFs.
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/model.h"
#include "inverse/identification.h"

namespace tmdfe::inverse::test {

inline constexpr double kMass = 65.0;
inline constexpr double kKx = 4e5, kCx = 356.0;  // totals of the four mounts along x

struct Rig {
  fem::Model model;
  Index body = -1;
  std::vector<Index> sensor_nodes;
  solver::DynamicSystem sys;
  Matrix T;       ///< n_full × n_reduced
  Matrix inputs;  ///< B: reduced DOF loads of Fx, Fy, Fz, Mx, My, Mz on the body (6 columns)

  /// Reduced sensor matrix of full-DOF rows: S_full · T.
  Matrix reduce_sensors(const Matrix& s_full) const { return s_full * T; }
  /// Three channels ux, uy, uz at sensor point k.
  Matrix triaxial(Index k) const {
    Matrix s = Matrix::Zero(3, model.n_dofs());
    for (int c = 0; c < 3; ++c) s(c, fem::dof_index(sensor_nodes[k], c)) = 1.0;
    return reduce_sensors(s);
  }
  /// One channel: component c (0..2) at sensor point k.
  Matrix uniaxial(Index k, int c) const {
    Matrix s = Matrix::Zero(1, model.n_dofs());
    s(0, fem::dof_index(sensor_nodes[k], c)) = 1.0;
    return reduce_sensors(s);
  }
  /// The body reference's six motions ux..rz.
  Matrix reference() const {
    Matrix s = Matrix::Zero(6, model.n_dofs());
    for (int c = 0; c < 6; ++c) s(c, fem::dof_index(body, c)) = 1.0;
    return reduce_sensors(s);
  }
  /// Triaxial channels of several sensor points stacked.
  Matrix triaxial(const std::vector<Index>& points) const {
    Matrix s(3 * static_cast<Index>(points.size()), sys.n_dofs());
    for (std::size_t i = 0; i < points.size(); ++i) {
      s.middleRows(3 * static_cast<Index>(i), 3) = triaxial(points[i]);
    }
    return s;
  }
};

inline Rig make_rig(const std::vector<Vec3>& sensor_points) {
  Rig r;
  fem::Model& m = r.model;
  r.body = m.mesh.add_node(Vec3::Zero(), "pump");
  m.masses.push_back({r.body, kMass, Vec3(2.32, 2.32, 0.73).asDiagonal(), Vec3::Zero()});
  for (double y : {-0.15, 0.15}) {
    for (double x : {-0.15, 0.15}) {
      const Vec3 p(x, y, 0.0);
      const Index n = m.mesh.add_node(p);
      m.links.push_back({r.body, n});
      fem::Spring s;
      s.n1 = n;
      s.location = p;
      s.k << 1.0e5, 2.375e5, 2.375e5, 0, 0, 0;
      s.c << 89.0, 181.25, 169.25, 0, 0, 0;
      m.springs.push_back(s);
    }
  }
  for (const Vec3& p : sensor_points) {
    const Index n = m.mesh.add_node(p);
    m.links.push_back({r.body, n});
    r.sensor_nodes.push_back(n);
  }
  const fem::GlobalMatrices g = fem::assemble(m);
  const fem::Constraints con(m);
  r.sys.K = con.reduce(g.K);
  r.sys.M = con.reduce(g.M);
  r.sys.C = con.reduce(g.C);
  r.T = Matrix(con.T());
  Matrix b_full = Matrix::Zero(m.n_dofs(), 6);
  for (int c = 0; c < 6; ++c) b_full(fem::dof_index(r.body, c), c) = 1.0;
  r.inputs = con.reduce_rhs(b_full);
  return r;
}

/// Response spectra Y = S D(ω)⁻¹ (B F) by one direct solve per line with the combined load
/// (a route independent of inverse::receptance). F is 6 × n_lines.
inline ComplexMatrix synthesise(const Rig& rig, const Matrix& sensors,
                                const std::vector<double>& frequency_hz,
                                const ComplexMatrix& forces) {
  solver::DirectHarmonicSolver direct(rig.sys);
  ComplexMatrix y(sensors.rows(), forces.cols());
  const ComplexMatrix loads = rig.inputs.cast<Complex>() * forces;
  for (std::size_t j = 0; j < frequency_hz.size(); ++j) {
    ComplexMatrix q;
    const Index c = static_cast<Index>(j);
    direct.solve(2 * std::numbers::pi * frequency_hz[j], 0.0, loads.col(c), q);
    y.col(c) = sensors.cast<Complex>() * q;
  }
  return y;
}

/// Seeded circular complex Gaussian noise, standard deviation `sigma` per entry.
inline ComplexMatrix complex_noise(Index rows, Index cols, double sigma, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0.0, sigma / std::sqrt(2.0));
  ComplexMatrix e(rows, cols);
  for (Index j = 0; j < cols; ++j) {
    for (Index i = 0; i < rows; ++i) e(i, j) = Complex(n(gen), n(gen));
  }
  return e;
}

/// The study's unbalance at 47 Hz: 3.0 N (x), 1.8 N (y, 90° ahead), 2.0 N (z), no moments.
inline ComplexVector unbalance() {
  ComplexVector f = ComplexVector::Zero(6);
  f << 3.0, Complex(0.0, 1.8), 2.0, 0.0, 0.0, 0.0;
  return f;
}

inline double rel_err(const ComplexMatrix& a, const ComplexMatrix& ref) {
  return (a - ref).norm() / ref.norm();
}

}  // namespace tmdfe::inverse::test
