/// \file Craig–Bampton-reduced DesignModel (see the header for what is exact).
#include "absorber/reduced_design.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "common/error.h"

namespace tmdfe::absorber {

namespace {

enum Which { kK, kM, kC, kKh, kG };

const SparseMatrix& part(const solver::DynamicSystem& s, int w) {
  const SparseMatrix* a[5] = {&s.K, &s.M, &s.C, &s.Kh, &s.G};
  return *a[w];
}

SparseMatrix& part(solver::DynamicSystem& s, int w) {
  SparseMatrix* a[5] = {&s.K, &s.M, &s.C, &s.Kh, &s.G};
  return *a[w];
}

bool present(const SparseMatrix& a) { return a.rows() > 0 && a.cols() > 0; }

const char* matrix_name(int w) {
  static const char* names[5] = {"K", "M", "C", "K_h", "G"};
  return names[w];
}

/// A square sparse matrix whose pattern is the leading n×n block filled completely (CSC,
/// rows sorted), size `size`: values written in dense column-major order.
SparseMatrix filled_pattern(Index n, Index size) {
  std::vector<Triplet> t;
  t.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) t.emplace_back(i, j, 1.0);
  SparseMatrix s(size, size);
  s.setFromTriplets(t.begin(), t.end());
  s.makeCompressed();
  return s;
}

/// The pattern with the leading block's values from a dense column-major matrix.
SparseMatrix with_values(const SparseMatrix& pattern, const Matrix& a) {
  SparseMatrix s = pattern;
  TMDFE_ASSERT(s.nonZeros() == a.size());
  std::copy(a.data(), a.data() + a.size(), s.valuePtr());
  return s;
}

}  // namespace

ReducedDesign::ReducedDesign(const DesignModel& full, const Vector& p0,
                             std::vector<Index> boundary,
                             const solver::CraigBamptonOptions& options)
    : full_(full), p0_(p0), boundary_(std::move(boundary)) {
  const auto t0 = std::chrono::steady_clock::now();
  const Index n = full_.n_dofs();
  TMDFE_ASSERT(p0_.size() == full_.n_parameters());
  if (boundary_.empty()) throw InputError("reduction: the boundary (interface) DOF set is empty");
  position_.assign(static_cast<std::size_t>(n), -1);
  for (std::size_t k = 0; k < boundary_.size(); ++k) {
    const Index b = boundary_[k];
    if (b < 0 || b >= n || position_[static_cast<std::size_t>(b)] >= 0) {
      throw InputError("reduction: boundary DOF " + std::to_string(b) +
                       " is out of range 0.." + std::to_string(n - 1) + " or listed twice");
    }
    position_[static_cast<std::size_t>(b)] = static_cast<Index>(k);
  }

  // Every parameter must act on the boundary block only: then the update E(ΔA)_bb Eᵀ is the
  // exact projection of ΔA (the interior rows of T never meet it).
  std::array<bool, 5> varies{};
  for (Index i = 0; i < full_.n_parameters(); ++i) {
    solver::DynamicSystem d;
    full_.derivative(p0_, i, d);
    for (int w = 0; w < 5; ++w) {
      const SparseMatrix& a = part(d, w);
      if (!present(a)) continue;
      for (Index j = 0; j < a.outerSize(); ++j) {
        for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
          if (it.value() == 0.0) continue;
          varies[static_cast<std::size_t>(w)] = true;
          const Index bad = position_[static_cast<std::size_t>(it.row())] < 0 ? it.row()
                            : position_[static_cast<std::size_t>(j)] < 0    ? j
                                                                             : -1;
          if (bad >= 0) {
            throw InputError("reduction: parameter '" + full_.parameters()[i].name +
                             "' changes " + matrix_name(w) + " at DOF " + std::to_string(bad) +
                             ", which is interior; expected every DOF a design parameter "
                             "touches in the boundary (interface) set");
          }
        }
      }
    }
  }

  solver::DynamicSystem s0;
  full_.assemble(p0_, s0);
  TMDFE_ASSERT(s0.n_dofs() == n);
  const solver::CraigBamptonModel cb = solver::craig_bampton(s0, boundary_, options);
  T_ = cb.T;
  n_reduced_ = static_cast<Index>(T_.cols());
  block0_ = boundary_blocks(s0);
  {
    solver::DynamicSystem v0;
    if (full_.assemble_varying(p0_, v0)) varying0_ = boundary_blocks(v0);
  }
  for (int w = 0; w < 5; ++w) {
    const SparseMatrix& a = part(s0, w);
    const bool has = present(a) && a.nonZeros() > 0;
    present_[static_cast<std::size_t>(w)] = has || varies[static_cast<std::size_t>(w)];
    if (!present_[static_cast<std::size_t>(w)]) continue;
    reduced0_[static_cast<std::size_t>(w)] =
        has ? Matrix(T_.transpose() * (a * T_)) : Matrix::Zero(n_reduced_, n_reduced_);
    if (block0_[static_cast<std::size_t>(w)].size() == 0) {
      block0_[static_cast<std::size_t>(w)] = Matrix::Zero(n_boundary(), n_boundary());
    }
  }
  dense_pattern_ = filled_pattern(n_reduced_, n_reduced_);
  block_pattern_ = filled_pattern(n_boundary(), n_reduced_);
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::array<Matrix, 5> ReducedDesign::boundary_blocks(const solver::DynamicSystem& s) const {
  std::array<Matrix, 5> out;
  const Index nb = n_boundary();
  for (int w = 0; w < 5; ++w) {
    const SparseMatrix& a = part(s, w);
    if (!present(a)) continue;
    Matrix& b = out[static_cast<std::size_t>(w)];
    b.setZero(nb, nb);
    // Column-major: visit the boundary columns only, keep their boundary rows.
    for (Index c = 0; c < nb; ++c) {
      for (SparseMatrix::InnerIterator it(a, boundary_[static_cast<std::size_t>(c)]); it; ++it) {
        const Index r = position_[static_cast<std::size_t>(it.row())];
        if (r >= 0) b(r, c) = it.value();
      }
    }
  }
  return out;
}

void ReducedDesign::assemble(const Vector& p, solver::DynamicSystem& sys) const {
  solver::DynamicSystem s;
  // Only the varying part when the model splits it: A(p)_bb − A(p₀)_bb = V(p)_bb − V(p₀)_bb.
  const bool split = full_.assemble_varying(p, s);
  if (!split) full_.assemble(p, s);
  std::array<Matrix, 5> blocks = boundary_blocks(s);
  if (split) {
    for (std::size_t k = 0; k < 5; ++k) {
      if (blocks[k].size() == 0) blocks[k] = Matrix::Zero(n_boundary(), n_boundary());
      if (varying0_[k].size() > 0) blocks[k] -= varying0_[k];
      if (block0_[k].size() > 0) blocks[k] += block0_[k];
    }
  }
  const Index nb = n_boundary();
  for (int w = 0; w < 5; ++w) {
    const auto k = static_cast<std::size_t>(w);
    SparseMatrix& out = part(sys, w);
    if (!present_[k]) {
      out.resize(0, 0);
      continue;
    }
    // Tᵀ A(p₀) T + Eᵀ (A(p) − A(p₀))_bb E
    Matrix a = reduced0_[k];
    if (blocks[k].size() > 0) {
      a.topLeftCorner(nb, nb) += blocks[k] - block0_[k];
    } else {
      a.topLeftCorner(nb, nb) -= block0_[k];
    }
    out = with_values(dense_pattern_, a);
  }
}

void ReducedDesign::derivative(const Vector& p, Index i, solver::DynamicSystem& d) const {
  solver::DynamicSystem f;
  full_.derivative(p, i, f);
  const std::array<Matrix, 5> blocks = boundary_blocks(f);
  for (int w = 0; w < 5; ++w) {
    const auto k = static_cast<std::size_t>(w);
    SparseMatrix& out = part(d, w);
    if (blocks[k].size() == 0) {
      out.resize(0, 0);
      continue;
    }
    out = with_values(block_pattern_, blocks[k]);
  }
}

Vector ReducedDesign::reduce(const Vector& v) const {
  TMDFE_ASSERT(v.size() == T_.rows());
  // Tᵀv over the non-zeros of v only (outputs and point loads touch a few DOFs).
  Vector r = Vector::Zero(n_reduced_);
  for (Index j = 0; j < v.size(); ++j) {
    if (v(j) != 0.0) r += v(j) * T_.row(j).transpose();
  }
  return r;
}

ComplexVector ReducedDesign::reduce(const ComplexVector& v) const {
  TMDFE_ASSERT(v.size() == T_.rows());
  ComplexVector r = ComplexVector::Zero(n_reduced_);
  for (Index j = 0; j < v.size(); ++j) {
    if (v(j) != Complex(0.0)) r += v(j) * T_.row(j).transpose().cast<Complex>();
  }
  return r;
}

ComplexMatrix ReducedDesign::expand(const ComplexMatrix& q_red) const {
  TMDFE_ASSERT(q_red.rows() == n_reduced_);
  return T_.cast<Complex>() * q_red;
}

std::vector<OutputFunctional> ReducedDesign::outputs(const Vector& p) const {
  std::vector<OutputFunctional> out = full_.outputs(p);
  for (OutputFunctional& o : out) o.ell = reduce(o.ell);
  return out;
}

Vector ReducedDesign::output_derivative(const Vector& p, Index k, Index i) const {
  return reduce(full_.output_derivative(p, k, i));
}

Vector ReducedDesign::interface_frequencies_hz() const {
  // Recovered from the reduced matrices' modal block: η rows of Tᵀ K T are diag(λ) for
  // mass-normalised fixed-interface modes.
  const Index nb = n_boundary(), m = n_modes();
  Vector f(m);
  for (Index j = 0; j < m; ++j) {
    const double lambda = reduced0_[kK](nb + j, nb + j) / reduced0_[kM](nb + j, nb + j);
    f(j) = std::sqrt(std::max(lambda, 0.0)) / (2.0 * std::numbers::pi);
  }
  return f;
}

}  // namespace tmdfe::absorber
