#pragma once
/// \file The square plates of the shell frequency convergence tests
/// (shell_mitc6_convergence_test.cpp, shell_mitc9_convergence_test.cpp): the NAFEMS plate
/// material, a plate grid with its shells, the lowest frequencies through assembly,
/// constraints and the modal solver, the hard simple support and the FV16 clamped edge, the
/// exact Reissner–Mindlin frequencies and the least-squares convergence rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/model.h"
#include "mesh/structured.h"
#include "solver/modal_solver.h"

namespace tmdfe::fem::plate_frequency {

inline const Material kNafems{200e9, 0.3, 8000};

struct PlateMesh {
  Model model;
  mesh::StructuredGrid grid;
  int lines = 0;  ///< node lines per direction − 1
};

/// The a × a grid of n × n cells in the x–y plane (no shells yet).
inline PlateMesh plate_grid(double a, int n, const mesh::PlateOptions& o) {
  PlateMesh p;
  p.grid = mesh::rectangular_plate(p.model.mesh, Vec3::Zero(), Vec3(a, 0, 0), Vec3(0, a, 0), n, n,
                                   o);
  p.lines = o.quadratic ? 2 * n : n;
  return p;
}

/// Adds a shell of thickness t (m) in the NAFEMS material.
inline void add_shell(PlateMesh& p, const ShellNodes& nodes, double t) {
  Shell s;
  s.nodes = nodes;
  s.thickness = t;
  s.material = kNafems;
  p.model.shells.push_back(s);
}

inline std::vector<double> lowest_hz(const Model& m, int n) {
  const GlobalMatrices g = assemble(m);
  const Constraints con(m);
  solver::ModalOptions o;
  o.n_modes = n;
  const auto r = solver::solve_modes(con.reduce(g.K), con.reduce(g.M), o);
  EXPECT_EQ(r.status, solver::ModalStatus::success) << r.message;
  return {r.frequencies_hz.data(), r.frequencies_hz.data() + n};
}

/// Lowest six with hard simple support on all edges (w and the tangential rotation),
/// membrane and drilling fixed everywhere (a flat plate's membrane is decoupled).
inline std::vector<double> simply_supported_hz(PlateMesh p) {
  for (int j = 0; j <= p.lines; ++j) {
    for (int i = 0; i <= p.lines; ++i) {
      const Index v = p.grid.node(i, j);
      for (int c : {0, 1, 5}) p.model.fixed.push_back({v, c});
      const bool x_edge = i == 0 || i == p.lines, y_edge = j == 0 || j == p.lines;
      if (x_edge || y_edge) p.model.fixed.push_back({v, 2});
      if (x_edge) p.model.fixed.push_back({v, 3});
      if (y_edge) p.model.fixed.push_back({v, 4});
    }
  }
  return lowest_hz(p.model, 6);
}

/// Lowest six with the edge x = 0 clamped (all six DOF), as in NAFEMS FV16.
inline std::vector<double> clamped_edge_hz(PlateMesh p) {
  for (int j = 0; j <= p.lines; ++j) {
    for (int c = 0; c < 6; ++c) p.model.fixed.push_back({p.grid.node(0, j), c});
  }
  return lowest_hz(p.model, 6);
}

/// Exact lowest six: per (m, n) the lower root of det(K − ω²M) = 0 with
/// K = [κGt k², κGt k²; κGt k², κGt k² + D k⁴], M = diag(ρt, ρt³k²/12), k² = π²(m² + n²)/a²
/// (w = W sin sin, rotations ∇φ with φ = Φ sin sin; exact for the hard support).
inline std::vector<double> ss_plate_exact_hz(double a, double t, const Material& mat) {
  const double D = mat.E * t * t * t / (12 * (1 - mat.nu * mat.nu));
  const double S = 5.0 / 6.0 * mat.G() * t;
  std::vector<double> f;
  for (int m = 1; m <= 4; ++m) {
    for (int n = 1; n <= 4; ++n) {
      const double k2 = std::numbers::pi * std::numbers::pi * (m * m + n * n) / (a * a);
      const double k11 = S * k2, k12 = S * k2, k22 = S * k2 + D * k2 * k2;
      const double m1 = mat.rho * t, m2 = mat.rho * t * t * t * k2 / 12;
      // m1 m2 λ² − (k11 m2 + k22 m1) λ + (k11 k22 − k12²) = 0, lower root.
      const double b = k11 * m2 + k22 * m1, c = k11 * k22 - k12 * k12;
      const double lambda = (b - std::sqrt(b * b - 4 * m1 * m2 * c)) / (2 * m1 * m2);
      f.push_back(std::sqrt(lambda) / (2 * std::numbers::pi));
    }
  }
  std::sort(f.begin(), f.end());
  f.resize(6);
  return f;
}

/// Least-squares slope of log|error| against log(h) over the given meshes.
inline double rate(const std::vector<int>& n, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double k = static_cast<double>(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(1.0 / n[i]), y = std::log(std::abs(err[i]));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

}  // namespace tmdfe::fem::plate_frequency
