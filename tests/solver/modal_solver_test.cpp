#include "solver/modal_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "test_matrices.h"

namespace tmdfe::solver {
namespace {

/// Options that force the Lanczos path even for the small test problems.
ModalOptions lanczos_options() {
  ModalOptions o;
  o.dense_limit = 0;
  return o;
}

using DenseGeneralized = Eigen::GeneralizedSelfAdjointEigenSolver<Matrix>;

double hz(double lambda) { return std::sqrt(lambda) / (2.0 * std::numbers::pi); }

/// Free–free chain of n unit masses: λ_j = 4k sin²(jπ/2n).
double chain_eigenvalue(Index n, double k, Index j) {
  const double s = std::sin(j * std::numbers::pi / (2.0 * n));
  return 4.0 * k * s * s;
}

void expect_mass_orthonormal(const ModalResult& r, const SparseMatrix& m, double tol) {
  const Matrix g = r.modes.transpose() * (m * r.modes);
  EXPECT_LT((g - Matrix::Identity(g.rows(), g.cols())).cwiseAbs().maxCoeff(), tol);
}

TEST(SolveModes, OverflowingStiffnessIsNeverReportedAsConverged) {
  // K ~ 1e300 (a Young's modulus of 1e300): ‖Kφ‖² overflows, every residual is NaN. Both
  // paths (dense for small models, Lanczos) must fail rather than report NaN residuals.
  for (const bool lanczos : {false, true}) {
    auto [k, m] = test::grid_problem(18, 16, 1.0, 0.85, 42);
    k *= 1e300;
    ModalOptions dense;
    dense.dense_limit = 1000;
    const ModalResult r = solve_modes(k, m, lanczos ? lanczos_options() : dense);
    EXPECT_NE(r.status, ModalStatus::success) << (lanczos ? "Lanczos" : "dense");
    if (!lanczos) {  // Lanczos may already fail inside Spectra, with its own message
      EXPECT_EQ(r.status, ModalStatus::not_converged);
      EXPECT_NE(r.message.find("not finite"), std::string::npos) << r.message;
    }
  }
}

TEST(SolveModes, LowestModesMatchDenseGeneralizedEigensolver) {
  const auto [k, m] = test::grid_problem(18, 16, 1.0, 0.85, 42);  // 288 DOF
  const DenseGeneralized dense{Matrix(k), Matrix(m)};
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.n_modes = 12;
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  ASSERT_EQ(r.eigenvalues.size(), 12);
  EXPECT_EQ(r.sturm_count, r.sturm_expected);
  EXPECT_GE(r.sturm_count, 12);
  for (Index j = 0; j < 12; ++j) {
    const double lam = dense.eigenvalues()[j];
    EXPECT_NEAR(r.eigenvalues[j], lam, 1e-9 * lam) << j;
    EXPECT_NEAR(r.frequencies_hz[j], hz(lam), 1e-9 * hz(lam)) << j;
    const Vector phi_dense = dense.eigenvectors().col(j);  // M-normalised by Eigen
    EXPECT_NEAR(std::abs(r.modes.col(j).dot(m * phi_dense)), 1.0, 1e-8) << j;
    EXPECT_LT(r.relative_residuals[j], 1e-8) << j;
    // Sign convention: the largest-magnitude component is positive.
    Index imax = 0;
    r.modes.col(j).cwiseAbs().maxCoeff(&imax);
    EXPECT_GT(r.modes(imax, j), 0.0);
  }
  expect_mass_orthonormal(r, m, 1e-10);
  EXPECT_GE(r.n_factorizations, 2);  // shift + Sturm check
}

TEST(SolveModes, FreeChainFindsRigidModeThenElasticModes) {
  const Index n = 200;
  const SparseMatrix k = test::chain_stiffness(n, 1.0e4, false);
  const SparseMatrix m = test::diagonal(Vector::Ones(n));
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.n_modes = 8;
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  ASSERT_EQ(r.eigenvalues.size(), 8);
  EXPECT_LT(r.shift_used, 0.0);
  EXPECT_LT(std::abs(r.eigenvalues[0]), 1e-8);
  EXPECT_LT(std::abs(r.frequencies_hz[0]), 1e-4);
  // Rigid mode: uniform translation 1/√n, positive by the sign convention.
  EXPECT_LT((r.modes.col(0) - Vector::Constant(n, 1.0 / std::sqrt(double(n)))).norm(), 1e-8);
  for (Index j = 1; j < 8; ++j) {
    const double lam = chain_eigenvalue(n, 1.0e4, j);
    EXPECT_NEAR(r.eigenvalues[j], lam, 1e-9 * lam) << j;
  }
  for (Index j = 0; j < 8; ++j) EXPECT_LT(r.relative_residuals[j], 1e-8) << j;
  expect_mass_orthonormal(r, m, 1e-10);
}

TEST(SolveModes, FreeTrussHasSixRigidModesThenElasticModes) {
  const auto [k, m] = test::free_truss(70, 0.45, 9);  // 210 DOF
  const DenseGeneralized dense{Matrix(k), Matrix(m)};
  ASSERT_LT(std::abs(dense.eigenvalues()[5]), 1e-10 * dense.eigenvalues()[6]);  // rigid truss
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.n_modes = 14;
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  const double lam6 = dense.eigenvalues()[6];
  for (Index j = 0; j < 6; ++j) EXPECT_LT(std::abs(r.eigenvalues[j]), 1e-9 * lam6) << j;
  for (Index j = 6; j < 14; ++j) {
    const double lam = dense.eigenvalues()[j];
    EXPECT_NEAR(r.eigenvalues[j], lam, 1e-9 * lam) << j;
    EXPECT_NEAR(std::abs(r.modes.col(j).dot(m * dense.eigenvectors().col(j))), 1.0, 1e-7) << j;
  }
  for (Index j = 0; j < 14; ++j) EXPECT_LT(r.relative_residuals[j], 1e-8) << j;
  // The six computed rigid modes span the dense rigid space: the projection is the identity.
  const Matrix p = r.modes.leftCols(6).transpose() * (m * dense.eigenvectors().leftCols(6));
  EXPECT_LT((p * p.transpose() - Matrix::Identity(6, 6)).norm(), 1e-7);
  expect_mass_orthonormal(r, m, 1e-10);
}

/// Four identical free-fixed chains of 50 DOF plus one stiffer chain of 60: every eigenvalue of
/// the identical chains is exactly 4-fold repeated (K block-diagonal, M = diag of masses).
std::pair<SparseMatrix, SparseMatrix> repeated_chains() {
  const Index n = 4 * 50 + 60;
  SparseMatrix k(n, n);
  for (Index c = 0; c < 4; ++c) k += test::chain_stiffness(50, 2.0e3, true, 50 * c, n);
  k += test::chain_stiffness(60, 7.3e3, true, 200, n);
  Vector mass = Vector::Constant(n, 1.5);
  mass.tail(60).setConstant(0.8);
  return {k, test::diagonal(mass)};
}

TEST(SolveModes, BandReturnsExactlyTheModesInTheBand) {
  const auto [k, m] = test::grid_problem(17, 14, 1.0, 0.9, 21);
  const Vector lam = DenseGeneralized(Matrix(k), Matrix(m), Eigen::EigenvaluesOnly).eigenvalues();
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.band_hz_min = hz(0.5 * (lam[9] + lam[10]));
  opts.band_hz_max = hz(0.5 * (lam[24] + lam[25]));
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  ASSERT_EQ(r.eigenvalues.size(), 15);
  EXPECT_EQ(r.sturm_count, 15);
  for (Index j = 0; j < 15; ++j) EXPECT_NEAR(r.eigenvalues[j], lam[10 + j], 1e-9 * lam[10 + j]);
  expect_mass_orthonormal(r, m, 1e-10);
  for (Index j = 0; j < 15; ++j) EXPECT_LT(r.relative_residuals[j], 1e-8) << j;
}

TEST(SolveModes, BandEdgeJustAboveARepeatedEigenvalue) {
  const auto [k, m] = repeated_chains();
  const Vector lam = DenseGeneralized(Matrix(k), Matrix(m), Eigen::EigenvaluesOnly).eigenvalues();
  // Find a 4-fold cluster in the middle of the spectrum.
  Index c = 40;
  while (!(std::abs(lam[c + 3] - lam[c]) < 1e-9 * lam[c] && lam[c + 4] > lam[c] * (1 + 1e-6) &&
           lam[c - 1] < lam[c] * (1 - 1e-6))) {
    ++c;
  }
  const double cluster = lam[c];
  // Upper edge just above the cluster: all four members are inside.
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.band_hz_min = hz(0.5 * (lam[c - 6] + lam[c - 5]));
  opts.band_hz_max = hz(cluster) * (1 + 1e-7);
  ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  ASSERT_EQ(r.eigenvalues.size(), 9);
  for (Index j = 5; j < 9; ++j) EXPECT_NEAR(r.eigenvalues[j], cluster, 1e-9 * cluster);
  expect_mass_orthonormal(r, m, 1e-9);
  // Lower edge just above the cluster: none of them is inside. Upper edge between two
  // distinct eigenvalues a few clusters higher.
  Index u = c + 9;
  while (!(lam[u] > lam[u - 1] * (1 + 1e-6))) ++u;
  opts.band_hz_min = hz(cluster) * (1 + 1e-7);
  opts.band_hz_max = hz(0.5 * (lam[u - 1] + lam[u]));
  r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  ASSERT_EQ(r.eigenvalues.size(), u - (c + 4));
  for (Index j = 0; j < u - (c + 4); ++j) {
    EXPECT_NEAR(r.eigenvalues[j], lam[c + 4 + j], 1e-9 * lam[c + 4 + j]);
  }
  expect_mass_orthonormal(r, m, 1e-9);
}

TEST(SolveModes, RepeatedClusterCutByNModesIsNotAMissedMode) {
  // K = diag(λ·m), M = diag(m): eigenvalues 1, 2, 3 (×7, like NAFEMS FV2), 4, 5, ... exact.
  const Index n = 300;
  Vector lam(n);
  lam << 1.0, 2.0, Vector::Constant(7, 3.0), Vector::LinSpaced(n - 9, 4.0, 4.0 + (n - 10));
  Vector mass(n);
  for (Index i = 0; i < n; ++i) mass[i] = 1.0 + 0.5 * std::sin(0.7 * i);
  const SparseMatrix k = test::diagonal(lam.cwiseProduct(mass));
  const SparseMatrix m = test::diagonal(mass);
  for (int n_modes : {4, 5, 9, 10}) {
    ModalOptions opts;
    opts.dense_limit = 0;  // these tests exercise the Lanczos path
    opts.n_modes = n_modes;
    const ModalResult r = solve_modes(k, m, opts);
    ASSERT_EQ(r.status, ModalStatus::success) << n_modes << ": " << r.message;
    ASSERT_EQ(r.eigenvalues.size(), n_modes);
    for (Index j = 0; j < n_modes; ++j) EXPECT_NEAR(r.eigenvalues[j], lam[j], 1e-9 * lam[j]);
    EXPECT_EQ(r.sturm_count, n_modes <= 9 ? 9 : 10);
    EXPECT_EQ(r.sturm_expected, r.sturm_count);
    expect_mass_orthonormal(r, m, 1e-9);
  }
}

TEST(SolveModes, RepeatedChainClustersCutByNModes) {
  const auto [k, m] = repeated_chains();
  const Vector lam = DenseGeneralized(Matrix(k), Matrix(m), Eigen::EigenvaluesOnly).eigenvalues();
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.n_modes = 10;     // cuts a 4-fold cluster
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  for (Index j = 0; j < 10; ++j) EXPECT_NEAR(r.eigenvalues[j], lam[j], 1e-9 * lam[j]) << j;
  EXPECT_EQ(r.sturm_expected, r.sturm_count);
  expect_mass_orthonormal(r, m, 1e-9);
}

TEST(SolveModes, UserShiftInsideTheSpectrumStillGivesTheLowestModes) {
  const auto [k, m] = test::grid_problem(16, 15, 1.0, 0.8, 4);
  const Vector lam = DenseGeneralized(Matrix(k), Matrix(m), Eigen::EigenvaluesOnly).eigenvalues();
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.n_modes = 8;
  opts.shift = 0.5 * (lam[3] + lam[4]);
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  EXPECT_EQ(r.shift_used, opts.shift);
  for (Index j = 0; j < 8; ++j) EXPECT_NEAR(r.eigenvalues[j], lam[j], 1e-9 * lam[j]) << j;
}

TEST(SturmCount, CountsEigenvaluesBelowTheShift) {
  const Index n = 150;
  const SparseMatrix k = test::chain_stiffness(n, 50.0, false);
  const SparseMatrix m = test::diagonal(Vector::Ones(n));
  EXPECT_EQ(sturm_count(k, m, -1.0), 0);
  for (Index j : {1, 2, 10, 75, 149}) {
    const double sigma = 0.5 * (chain_eigenvalue(n, 50.0, j - 1) + chain_eigenvalue(n, 50.0, j));
    EXPECT_EQ(sturm_count(k, m, sigma), j) << j;
  }
  EXPECT_EQ(sturm_count(k, m, 1e9), n);
  EXPECT_EQ(sturm_count(k, m, 0.0), -1);  // σ = the rigid eigenvalue: singular
}

TEST(SolveModes, DofWithNeitherStiffnessNorMassIsReported) {
  const Index n = 100;
  SparseMatrix k = test::chain_stiffness(n, 1.0, true);
  Vector mass = Vector::Ones(n);
  // Cut DOF 42 out of the chain completely.
  for (Index j = 0; j < n; ++j) {
    for (SparseMatrix::InnerIterator it(k, j); it; ++it) {
      if (it.row() == 42 || j == 42) it.valueRef() = 0.0;
    }
  }
  mass[42] = 0.0;
  const ModalResult r = solve_modes(k, test::diagonal(mass), lanczos_options());
  EXPECT_EQ(r.status, ModalStatus::factorization_failed);
  EXPECT_EQ(r.failed_dof, 42);
  EXPECT_NE(r.message.find("DOF 42"), std::string::npos) << r.message;
}

TEST(SolveModes, MasslessFloatingPairIsAMechanism) {
  // DOFs 60 and 61 are joined to each other only, and carry no mass: K − σM is singular for
  // every σ, though neither DOF has a zero diagonal.
  const Index n = 100;
  std::vector<Triplet> t;
  for (Index i = 0; i < n; ++i) t.emplace_back(i, i, 2.0);
  for (Index i = 0; i + 1 < n; ++i) {
    if (i == 59 || i == 60 || i == 61) continue;
    t.emplace_back(i, i + 1, -1.0);
    t.emplace_back(i + 1, i, -1.0);
  }
  t.emplace_back(60, 61, -2.0);
  t.emplace_back(61, 60, -2.0);
  const SparseMatrix k = test::from_triplets(n, t);
  Vector mass = Vector::Ones(n);
  mass[60] = mass[61] = 0.0;
  const ModalResult r = solve_modes(k, test::diagonal(mass), lanczos_options());
  EXPECT_EQ(r.status, ModalStatus::factorization_failed);
  EXPECT_TRUE(r.failed_dof == 60 || r.failed_dof == 61) << r.failed_dof;
  EXPECT_NE(r.message.find("DOF 6"), std::string::npos) << r.message;
}

TEST(SolveModes, MasslessDofsMatchTheStaticallyCondensedProblem) {
  // Grounded chain, every odd DOF massless (lumped mass without rotational inertia, in small).
  // Reference: condense the massless DOFs, K_red = K_mm − K_m0 K_00⁻¹ K_0m, M_red = M_mm.
  const Index n = 160;
  const SparseMatrix k = test::chain_stiffness(n, 400.0, true);
  Vector mass = Vector::Zero(n);
  std::vector<Index> with_mass, massless;
  for (Index i = 0; i < n; ++i) {
    (i % 2 == 0 ? with_mass : massless).push_back(i);
    if (i % 2 == 0) mass[i] = 1.0 + 0.3 * std::cos(0.4 * i);
  }
  const SparseMatrix m = test::diagonal(mass);
  const Matrix kd(k);
  const auto block = [&](const std::vector<Index>& r, const std::vector<Index>& c) {
    Matrix b(r.size(), c.size());
    for (size_t i = 0; i < r.size(); ++i)
      for (size_t j = 0; j < c.size(); ++j) b(i, j) = kd(r[i], c[j]);
    return b;
  };
  const Matrix k_red = block(with_mass, with_mass) -
                       block(with_mass, massless) *
                           block(massless, massless).llt().solve(block(massless, with_mass));
  Vector m_red(with_mass.size());
  for (size_t i = 0; i < with_mass.size(); ++i) m_red[i] = mass[with_mass[i]];
  const DenseGeneralized dense{k_red, Matrix(m_red.asDiagonal())};

  ModalOptions opts;

  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.n_modes = 10;
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  for (Index j = 0; j < 10; ++j) {
    const double lam = dense.eigenvalues()[j];
    EXPECT_NEAR(r.eigenvalues[j], lam, 1e-9 * lam) << j;
    Vector phi_m(with_mass.size());
    for (size_t i = 0; i < with_mass.size(); ++i) phi_m[i] = r.modes(with_mass[i], j);
    EXPECT_NEAR(std::abs(phi_m.dot(m_red.asDiagonal() * dense.eigenvectors().col(j))), 1.0, 1e-8);
    EXPECT_LT(r.relative_residuals[j], 1e-8) << j;  // includes the massless rows: K_0· φ = 0
  }
  expect_mass_orthonormal(r, m, 1e-10);
}

TEST(SolveModes, MoreModesThanLanczosAllowsAreCappedAtNMinusOne) {
  const SparseMatrix k = test::chain_stiffness(12, 1.0, true);
  const SparseMatrix m = test::diagonal(Vector::Ones(12));
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.n_modes = 30;
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  EXPECT_EQ(r.eigenvalues.size(), 11);
  EXPECT_NE(r.message.find("capped"), std::string::npos) << r.message;
  const Vector lam = DenseGeneralized(Matrix(k), Matrix(m), Eigen::EigenvaluesOnly).eigenvalues();
  for (Index j = 0; j < 11; ++j) EXPECT_NEAR(r.eigenvalues[j], lam[j], 1e-9 * lam[j]);
}

/// Free straight frame along x: n_el Euler–Bernoulli elements of length h, 6 DOF per node
/// (u v w θx θy θz), steel bar b × d, consistent mass (Przemieniecki 1968, §11). Six rigid
/// modes; the median K_ii/M_ii is set by the rotational DOFs, far above the first elastic λ —
/// the spectrum of the 30-DOF CLI case that failed (4 elements, 8 modes).
std::pair<SparseMatrix, SparseMatrix> free_frame(Index n_el, double h, double b, double d) {
  const double e = 210e9, g = e / 2.6, rho = 7850.0;
  const double a = b * d, iz = b * d * d * d / 12, iy = d * b * b * b / 12;
  const double j =
      b * b * b * d * (1.0 / 3 - 0.21 * b / d * (1 - std::pow(b / d, 4) / 12));  // d ≥ b
  std::vector<Triplet> tk, tm;
  const auto add = [](std::vector<Triplet>& t, Index base, const std::vector<int>& dof,
                      const Matrix& ke) {
    for (size_t r = 0; r < dof.size(); ++r)
      for (size_t c = 0; c < dof.size(); ++c)
        t.emplace_back(base + dof[r], base + dof[c], ke(r, c));
  };
  Matrix bar(2, 2), bend(4, 4), bend_m(4, 4);
  bar << 1, -1, -1, 1;
  Matrix bar_m(2, 2);
  bar_m << 2, 1, 1, 2;
  bend << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h * h, -6 * h, 2 * h * h, -12, -6 * h, 12, -6 * h,
      6 * h, 2 * h * h, -6 * h, 4 * h * h;
  bend_m << 156, 22 * h, 54, -13 * h, 22 * h, 4 * h * h, 13 * h, -3 * h * h, 54, 13 * h, 156,
      -22 * h, -13 * h, -3 * h * h, -22 * h, 4 * h * h;
  // The x–z plane (w, θy) has θy = −w′: the same matrices with the rotation columns negated.
  const Vector flip = (Vector(4) << 1, -1, 1, -1).finished();
  const Matrix bend_y = flip.asDiagonal() * bend * flip.asDiagonal();
  const Matrix bend_my = flip.asDiagonal() * bend_m * flip.asDiagonal();
  for (Index el = 0; el < n_el; ++el) {
    const Index base = 6 * el;
    add(tk, base, {0, 6}, e * a / h * bar);
    add(tk, base, {3, 9}, g * j / h * bar);
    add(tk, base, {1, 5, 7, 11}, e * iz / (h * h * h) * bend);
    add(tk, base, {2, 4, 8, 10}, e * iy / (h * h * h) * bend_y);
    add(tm, base, {0, 6}, rho * a * h / 6 * bar_m);
    add(tm, base, {3, 9}, rho * (iy + iz) * h / 6 * bar_m);
    add(tm, base, {1, 5, 7, 11}, rho * a * h / 420 * bend_m);
    add(tm, base, {2, 4, 8, 10}, rho * a * h / 420 * bend_my);
  }
  const Index n = 6 * (n_el + 1);
  return {test::from_triplets(n, tk), test::from_triplets(n, tm)};
}

/// The lowest n_modes of (k, m) against the dense generalised eigensolver: rigid modes (dense
/// λ below 1e-10 λ_max) at ≈ 0 and spanning the dense rigid space, elastic λ to 1e-9, every
/// residual below 1e-8, M-orthonormal.
void expect_lowest_modes_match_dense(const SparseMatrix& k, const SparseMatrix& m,
                                     const ModalOptions& opts, const std::string& what) {
  const DenseGeneralized dense{Matrix(k), Matrix(m)};
  const Vector& lam = dense.eigenvalues();
  const Index n = k.rows();
  Index n_rigid = 0;
  while (n_rigid < n && lam[n_rigid] < 1e-10 * lam[n - 1]) ++n_rigid;
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << what << ": " << r.message;
  ASSERT_EQ(r.eigenvalues.size(), std::min<Index>(opts.n_modes, n - 1)) << what;
  const Index count = r.eigenvalues.size();
  for (Index j = 0; j < count; ++j) {
    if (j < n_rigid) {
      EXPECT_LT(std::abs(r.eigenvalues[j]), 1e-9 * lam[n_rigid]) << what << ", mode " << j;
    } else {
      EXPECT_NEAR(r.eigenvalues[j], lam[j], 1e-9 * lam[j]) << what << ", mode " << j;
    }
    EXPECT_LT(r.relative_residuals[j], 1e-8) << what << ", mode " << j;
  }
  expect_mass_orthonormal(r, m, 1e-9);
  if (count >= n_rigid && n_rigid > 0) {
    const Matrix p =
        r.modes.leftCols(n_rigid).transpose() * (m * dense.eigenvectors().leftCols(n_rigid));
    EXPECT_LT((p * p.transpose() - Matrix::Identity(n_rigid, n_rigid)).norm(), 1e-7) << what;
  }
}

TEST(SolveModes, SmallFreeFrameMatchesDenseForEveryModeCount) {
  // The failing CLI case: a free 1 m bar in 4 elements, 30 DOF, 6 rigid modes, 8 modes asked:
  // "mode 1 has relative residual 1". Which mode counts failed depended on rounding (BLAS); with
  // this 10 × 50 mm section, n_modes = 25 did here. A Lanczos basis of 20 or more exceeds half
  // of the 30 DOF, so both paths now solve it densely.
  const auto [k, m] = free_frame(4, 0.25, 0.01, 0.05);
  ASSERT_EQ(k.rows(), 30);
  const Vector lam = DenseGeneralized(Matrix(k), Matrix(m), Eigen::EigenvaluesOnly).eigenvalues();
  ASSERT_LT(std::abs(lam[5]), 1e-10 * lam[6]);  // exactly six rigid modes
  ASSERT_GT(lam[6], 1e-6 * lam[29]);
  for (const int dense_limit : {200, 0}) {
    for (int n_modes = 1; n_modes <= 29; ++n_modes) {
      ModalOptions opts;
      opts.dense_limit = dense_limit;
      opts.n_modes = n_modes;
      expect_lowest_modes_match_dense(
          k, m, opts,
          "dense_limit " + std::to_string(dense_limit) + ", n_modes " + std::to_string(n_modes));
    }
  }
}

TEST(SolveModes, SmallFreeProblemsOfEverySizeAndModeCount) {
  // n = 7..40, n_modes from 1 to n − 1: a free chain (one rigid mode), two free chains (a
  // 2-fold zero and repeated elastic pairs), a free 3D truss (six rigid modes, n = 3·nodes).
  for (Index n = 7; n <= 40; ++n) {
    const SparseMatrix m = test::diagonal(Vector::LinSpaced(n, 1.0, 2.0));
    std::vector<std::pair<std::string, SparseMatrix>> problems;
    problems.emplace_back("free chain", test::chain_stiffness(n, 1.0e4, false));
    problems.emplace_back("two chains",
                          SparseMatrix(test::chain_stiffness(n / 2, 5.0, false, 0, n) +
                                       test::chain_stiffness(n - n / 2, 5.0, false, n / 2, n)));
    for (const auto& [name, k] : problems) {
      for (const Index n_modes : {Index{1}, Index{2}, n / 4, n / 2, n - 2, n - 1}) {
        ModalOptions opts;
        opts.dense_limit = 0;  // the Lanczos driver; the default dense path is dense_modal_test
        opts.n_modes = static_cast<int>(n_modes);
        expect_lowest_modes_match_dense(
            k, m, opts, name + ", n " + std::to_string(n) + ", n_modes " + std::to_string(n_modes));
      }
    }
  }
  for (Index nodes = 3; nodes <= 13; ++nodes) {
    const auto [k, m] = test::free_truss(nodes, 10.0, static_cast<unsigned>(3 + nodes));
    const Index n = k.rows();
    for (const Index n_modes : {Index{1}, Index{5}, Index{6}, Index{8}, n - 2, n - 1}) {
      ModalOptions opts;
      opts.dense_limit = 0;
      opts.n_modes = static_cast<int>(n_modes);
      expect_lowest_modes_match_dense(
          k, m, opts, "truss, n " + std::to_string(n) + ", n_modes " + std::to_string(n_modes));
    }
  }
}

TEST(SolveModes, RigidClusterCutByNModesOnLanczos) {
  // 60-DOF free truss, 5 of its 6 rigid modes asked: Lanczos (basis 20 ≤ n/2) finds 5 rigid
  // modes, the Sturm check asks for the sixth, and the deflated run also computes elastic
  // modes. At the automatic σ₀ that run had a ν-spread of 1e8 and returned a rigid/elastic
  // mixture ("computed 7 modes below σ_c but the Sturm count is 6"); the shift is now refined
  // after it, as after a first run.
  const auto [k, m] = test::free_truss(20, 10.0, 23);
  for (const int n_modes : {5, 1, 3, 6}) {
    ModalOptions opts;
    opts.dense_limit = 0;
    opts.n_modes = n_modes;
    const ModalResult r = solve_modes(k, m, opts);
    EXPECT_NE(r.method.find("Lanczos"), std::string::npos) << r.method;
    EXPECT_EQ(r.sturm_count, 6) << n_modes;
    EXPECT_EQ(r.sturm_expected, 6) << n_modes;
    expect_lowest_modes_match_dense(k, m, opts, "n_modes " + std::to_string(n_modes));
  }
}

TEST(ParticipationFactors, RigidModeCarriesTheWholeMass) {
  const Index n = 80;
  const SparseMatrix k = test::chain_stiffness(n, 100.0, false);
  Vector mass(n);
  for (Index i = 0; i < n; ++i) mass[i] = 1.0 + 0.01 * i;
  const SparseMatrix m = test::diagonal(mass);
  ModalOptions opts;
  opts.dense_limit = 0;  // these tests exercise the Lanczos path
  opts.n_modes = 79;     // all but one: the sum of effective masses is then nearly the total
  const ModalResult r = solve_modes(k, m, opts);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  const Matrix gamma = participation_factors(r.modes, m, Matrix::Ones(n, 1));
  EXPECT_NEAR(gamma(0, 0) * gamma(0, 0), mass.sum(), 1e-9 * mass.sum());
  EXPECT_LT(gamma.bottomRows(78).cwiseAbs().maxCoeff(), 1e-7);
}

}  // namespace
}  // namespace tmdfe::solver

namespace tmdfe::solver::test {
TEST(ModalSolverEmpty, EmptySystemIsReportedNotCrashed) {
  const ModalResult r = solve_modes(SparseMatrix(0, 0), SparseMatrix(0, 0), ModalOptions{});
  EXPECT_EQ(r.status, ModalStatus::factorization_failed);
  EXPECT_EQ(r.message, "the system has no degrees of freedom");
}
}  // namespace tmdfe::solver::test
