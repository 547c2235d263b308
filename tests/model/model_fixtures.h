#pragma once
// Small models built in code for the assembly + constraints + modal solver tests.
#include <cmath>
#include <numbers>

#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/model.h"
#include "solver/modal_solver.h"

namespace tmdfe::testing {

/// Reduced K, M of a model (constraints applied).
struct Reduced {
  fem::GlobalMatrices full;
  fem::Constraints con;
  SparseMatrix K, M;
  explicit Reduced(const fem::Model& m)
      : full(fem::assemble(m)), con(m), K(con.reduce(full.K)), M(con.reduce(full.M)) {}
};

/// Straight beam along x from the origin, n elements; returns node indices 0..n.
inline void add_beam_line(fem::Model& m, double L, int n, const fem::SectionProperties& s,
                          const fem::Material& mat, const Vec3& up = Vec3::UnitZ()) {
  const Index first = m.mesh.add_node(Vec3::Zero(), "n0");
  for (int i = 1; i <= n; ++i) {
    m.mesh.add_node(Vec3(L * i / n, 0, 0), "n" + std::to_string(i));
    m.beams.push_back({first + i - 1, first + i, up, s, mat, 0});
  }
}

inline void fix_all(fem::Model& m, Index node) {
  for (int c = 0; c < 6; ++c) m.fixed.push_back({node, c});
}

inline double hz(double lambda) { return std::sqrt(lambda) / (2 * std::numbers::pi); }

}  // namespace tmdfe::testing
