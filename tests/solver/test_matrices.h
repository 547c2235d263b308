#pragma once
/// \file Small sparse test problems built in code (seeded): chains, grids, a free 3D truss.
#include <cmath>
#include <random>
#include <vector>

#include "common/types.h"

namespace tmdfe::solver::test {

inline SparseMatrix from_triplets(Index n, const std::vector<Triplet>& t) {
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

/// Spring chain of n unit masses, springs of stiffness k between neighbours; `grounded`
/// adds a spring from DOF 0 to the ground. Free (ungrounded) chain: one zero mode and
/// λ_j = 4k/m · sin²(jπ / 2n), j = 0..n−1.
inline SparseMatrix chain_stiffness(Index n, double k, bool grounded, Index offset = 0,
                                    Index total = -1) {
  std::vector<Triplet> t;
  if (total < 0) total = n;
  for (Index i = 0; i + 1 < n; ++i) {
    const Index a = offset + i, b = offset + i + 1;
    t.emplace_back(a, a, k);
    t.emplace_back(b, b, k);
    t.emplace_back(a, b, -k);
    t.emplace_back(b, a, -k);
  }
  if (grounded) t.emplace_back(offset, offset, k);
  return from_triplets(total, t);
}

/// 5-point Laplacian on an nx × ny grid with Dirichlet boundary, spacings hx, hy; plus the
/// matching Q1-like mass (tensor product of 1D [1/6 2/3 1/6]·h), perturbed on the diagonal by
/// a seeded ±5 % so that no eigenvalue repeats. Returns {K, M}, both SPD, n = nx·ny.
inline std::pair<SparseMatrix, SparseMatrix> grid_problem(Index nx, Index ny, double hx, double hy,
                                                          unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.95, 1.05);
  const Index n = nx * ny;
  const auto id = [nx](Index i, Index j) { return j * nx + i; };
  std::vector<Triplet> tk, tm;
  const double m1[3] = {hx / 6, 2 * hx / 3, hx / 6};
  const double m2[3] = {hy / 6, 2 * hy / 3, hy / 6};
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) {
      const Index p = id(i, j);
      tk.emplace_back(p, p, 2 / (hx * hx) + 2 / (hy * hy));
      if (i + 1 < nx) {
        tk.emplace_back(p, id(i + 1, j), -1 / (hx * hx));
        tk.emplace_back(id(i + 1, j), p, -1 / (hx * hx));
      }
      if (j + 1 < ny) {
        tk.emplace_back(p, id(i, j + 1), -1 / (hy * hy));
        tk.emplace_back(id(i, j + 1), p, -1 / (hy * hy));
      }
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const Index ii = i + di, jj = j + dj;
          if (ii < 0 || jj < 0 || ii >= nx || jj >= ny) continue;
          double v = m1[di + 1] * m2[dj + 1];
          if (di == 0 && dj == 0) v *= u(rng);
          tm.emplace_back(p, id(ii, jj), v);
        }
      }
    }
  }
  return {from_triplets(n, tk), from_triplets(n, tm)};
}

/// Random sparse symmetric matrix, ~`per_col` off-diagonals per column in [−1, 1], diagonal =
/// Σ|off-diagonal| + `diag_add` (SPD when diag_add > 0).
inline SparseMatrix random_spd(Index n, int per_col, double diag_add, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<Index> pick(0, n - 1);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  std::vector<Triplet> t;
  std::vector<double> diag(n, diag_add);
  for (Index j = 0; j < n; ++j) {
    for (int k = 0; k < per_col; ++k) {
      const Index i = pick(rng);
      if (i == j) continue;
      const double v = val(rng);
      t.emplace_back(i, j, v);
      t.emplace_back(j, i, v);
      diag[i] += std::abs(v);
      diag[j] += std::abs(v);
    }
  }
  for (Index j = 0; j < n; ++j) t.emplace_back(j, j, diag[j]);
  return from_triplets(n, t);
}

/// Free 3D truss: `n_nodes` seeded random points in a unit cube, axial springs between every
/// pair closer than `radius`, lumped masses. Generically rigid ⇒ exactly 6 zero modes.
inline std::pair<SparseMatrix, SparseMatrix> free_truss(Index n_nodes, double radius,
                                                        unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n_nodes);
  for (auto& p : x) p = Vec3(u(rng), u(rng), u(rng));
  const Index n = 3 * n_nodes;
  std::vector<Triplet> tk, tm;
  for (Index a = 0; a < n_nodes; ++a) {
    for (Index b = a + 1; b < n_nodes; ++b) {
      const Vec3 d = x[b] - x[a];
      const double len = d.norm();
      if (len > radius) continue;
      const Vec3 e = d / len;
      const Mat3 kb = (1.0 / len) * e * e.transpose();  // EA = 1
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          tk.emplace_back(3 * a + r, 3 * a + c, kb(r, c));
          tk.emplace_back(3 * b + r, 3 * b + c, kb(r, c));
          tk.emplace_back(3 * a + r, 3 * b + c, -kb(r, c));
          tk.emplace_back(3 * b + r, 3 * a + c, -kb(r, c));
        }
      }
    }
    const double mass = 0.5 + u(rng);
    for (int r = 0; r < 3; ++r) tm.emplace_back(3 * a + r, 3 * a + r, mass);
  }
  return {from_triplets(n, tk), from_triplets(n, tm)};
}

inline SparseMatrix diagonal(const Vector& d) {
  std::vector<Triplet> t;
  for (Index i = 0; i < d.size(); ++i) t.emplace_back(i, i, d[i]);
  return from_triplets(static_cast<Index>(d.size()), t);
}

}  // namespace tmdfe::solver::test
