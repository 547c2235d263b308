// The PETSc backend against the serial solvers on the same System, on 1 and 2 MPI ranks
// (mpirun -np N tmdfe-petsc): the rig case (beams, shells, mounts, rigid links, bar
// absorbers), the NAFEMS FV16 plate (24 × 24 MITC4) and a 3D portal frame with a machine on
// mounts. Frequencies to 1e-9 relative, the same Sturm counts, mode shapes MAC > 0.9999;
// static displacements to 1e-9 (MUMPS) and to 1e-6 (CG with GAMG at rtol 1e-12).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "common/error.h"
#include "fem/model_io.h"
#include "solver/cholmod_solver.h"
#include "solver/modal_solver.h"
#include "solver/petsc_client.h"
#include "study/build/build_model.h"
#include "study/build/system.h"
#include "study/case/case.h"

namespace tmdfe {
namespace {

namespace fs = std::filesystem;

struct Built {
  study::Case c;
  study::BuiltModel m;
  study::System s;
  explicit Built(const std::string& path)
      : c(study::read_case(path)),
        m(study::build_model(c)),
        s(study::build_system(c, m, study::MechanismCheck::when_needed,
                              fem::SystemParts::all())) {}  // the full M for the loads
};

std::string source(const std::string& rel) { return std::string(TMDFE_SOURCE_DIR) + "/" + rel; }

/// FV16: 10 m square, 50 mm steel plate clamped along one edge, n × n MITC4.
std::string fv16_case(int n) {
  const std::string path = ::testing::TempDir() + "/tmdfe_petsc_fv16_" + std::to_string(n) + "_" +
                           std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << "materials: {steel: {E: 200e9, nu: 0.3, rho: 8000}}\n"
                         "shell_sections: {plate: {thickness: 0.05, material: steel}}\n"
                         "platforms: {plate: {length: 10, width: 10, shell: plate, divisions: ["
                      << n << ", " << n << "], root: edge}}\n"
                         "analyses: [{type: modal, modes: 6}]\n";
  return path;
}

const Built& model(const std::string& which) {
  static const Built rig(source("cases/pump_rig.yaml"));
  static const Built plate(fv16_case(24));
  static const Built frame(source("cases/portal_frame.yaml"));
  return which == "rig" ? rig : which == "plate" ? plate : frame;
}

std::unique_ptr<solver::PetscProcessSolver> backend(const Built& b, int ranks,
                                                    solver::StaticMethod method =
                                                        solver::StaticMethod::direct) {
  solver::ProcessLaunch launch;
  launch.ranks = ranks;
  launch.worker = TMDFE_PETSC_WORKER;
  launch.launcher = TMDFE_MPIRUN;
  static int count = 0;
  launch.workdir = fs::path(::testing::TempDir()) /
                   ("tmdfe_petsc_test_" + std::to_string(::getpid()) + "_" + std::to_string(++count));
  return std::make_unique<solver::PetscProcessSolver>(fem::serialize_model(b.m.model),
                                                      b.s.K.rows(), method, std::move(launch));
}

double mac(const Vector& a, const Vector& b, const SparseMatrix& M) {
  const double ab = a.dot(M * b);
  return ab * ab / (a.dot(M * a) * b.dot(M * b));
}

void expect_same_modes(const solver::ModalResult& serial, const solver::ModalResult& dist,
                       const SparseMatrix& M) {
  ASSERT_EQ(serial.status, solver::ModalStatus::success) << serial.message;
  ASSERT_EQ(dist.status, solver::ModalStatus::success) << dist.message;
  ASSERT_EQ(dist.eigenvalues.size(), serial.eigenvalues.size());
  EXPECT_EQ(dist.sturm_count, serial.sturm_count);
  EXPECT_EQ(dist.sturm_expected, dist.sturm_count);
  for (Index i = 0; i < serial.eigenvalues.size(); ++i) {
    EXPECT_LT(std::abs(dist.eigenvalues(i) / serial.eigenvalues(i) - 1), 1e-9) << "mode " << i + 1;
    EXPECT_LT(dist.relative_residuals(i), 1e-8) << "mode " << i + 1;
    const double m = mac(serial.modes.col(i), dist.modes.col(i), M);
    EXPECT_GT(m, 0.9999) << "mode " << i + 1;
    // mass-normalised like the serial modes
    EXPECT_NEAR(dist.modes.col(i).dot(M * dist.modes.col(i)), 1.0, 1e-9) << "mode " << i + 1;
  }
}

class Modal : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(Modal, LowestModesEqualTheSerialSolvers) {
  const auto& [which, ranks] = GetParam();
  const Built& b = model(which);
  solver::ModalOptions opt;
  opt.n_modes = 12;
  opt.dense_limit = 0;  // the serial Lanczos path, not the dense one
  const solver::ModalResult serial = solver::solve_modes(b.s.K, b.s.M, opt);
  const auto be = backend(b, ranks);
  const solver::ModalResult dist = be->solve_modes(opt);
  expect_same_modes(serial, dist, b.s.M);
  ASSERT_EQ(be->history().size(), 1u);
  const solver::DistributedResult& r = be->history().front();
  ASSERT_EQ(static_cast<int>(r.ranks.size()), ranks);
  Index rows = 0;
  for (const solver::RankFigures& f : r.ranks) {
    EXPECT_GT(f.rows, 0);
    EXPECT_GT(f.elements, 0);
    rows += f.rows;
  }
  EXPECT_EQ(rows, b.s.K.rows());
  if (ranks > 1) EXPECT_GT(r.edge_cut, 0);
}

INSTANTIATE_TEST_SUITE_P(PetscBackend, Modal,
                         ::testing::Combine(::testing::Values("rig", "plate", "frame"),
                                            ::testing::Values(1, 2)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" +
                                  std::to_string(std::get<1>(info.param)) + "_ranks";
                         });

TEST(PetscBackend, BandByInertiaSlicingEqualsTheSerialBand) {
  const Built& b = model("plate");
  solver::ModalOptions opt;
  opt.band_hz_min = 0.9;
  opt.band_hz_max = 6.0;  // FV16 modes 2..5 (1.03, 2.58, 3.31, 3.75 Hz), not 1 (0.42) or 6 (6.56)
  opt.dense_limit = 0;
  const solver::ModalResult serial = solver::solve_modes(b.s.K, b.s.M, opt);
  ASSERT_EQ(serial.eigenvalues.size(), 4);
  const solver::ModalResult dist = backend(b, 2)->solve_modes(opt);
  expect_same_modes(serial, dist, b.s.M);
}

TEST(PetscBackend, AShiftedSearchFindsTheModesNearestTheShift) {
  const Built& b = model("frame");
  solver::ModalOptions opt;
  opt.n_modes = 4;
  opt.dense_limit = 0;
  const solver::ModalResult all = solver::solve_modes(b.s.K, b.s.M, [&] {
    solver::ModalOptions o = opt;
    o.n_modes = 12;
    return o;
  }());
  opt.shift = 0.5 * (all.eigenvalues(5) + all.eigenvalues(6));
  const solver::ModalResult serial = solver::solve_modes(b.s.K, b.s.M, opt);
  const solver::ModalResult dist = backend(b, 2)->solve_modes(opt);
  ASSERT_EQ(dist.status, solver::ModalStatus::success) << dist.message;
  // both: the lowest modes up to the Sturm-proven count, whatever the shift
  ASSERT_EQ(dist.eigenvalues.size(), serial.eigenvalues.size());
  for (Index i = 0; i < serial.eigenvalues.size(); ++i) {
    EXPECT_LT(std::abs(dist.eigenvalues(i) / serial.eigenvalues(i) - 1), 1e-9) << i;
  }
}

TEST(PetscBackend, FineFv16FrequenciesAreRayleighQuotientsEqualToTheSerialOnes) {
  // 128 × 128 MITC4 (99 072 DOF): SLEPc's σ + 1/θ is off by an absolute 1e-7 rad²/s² here
  // that moves with σ (2e-8..8e-8 of λ₁ at three shifts, bench/petsc_bench.py); the Rayleigh
  // quotients the backend returns agree with the serial ones to their round-off.
  const Built b(fv16_case(128));
  for (const double shift_hz : {std::nan(""), 0.3}) {
    solver::ModalOptions opt;
    opt.n_modes = 6;
    if (std::isfinite(shift_hz)) opt.shift = std::pow(2 * std::numbers::pi * shift_hz, 2);
    const solver::ModalResult serial = solver::solve_modes(b.s.K, b.s.M, opt);
    const solver::ModalResult dist = backend(b, 2)->solve_modes(opt);
    ASSERT_EQ(dist.status, solver::ModalStatus::success) << dist.message;
    ASSERT_EQ(dist.eigenvalues.size(), serial.eigenvalues.size());
    for (Index i = 0; i < serial.eigenvalues.size(); ++i) {
      // The round-off bound of φᵀKφ, ε·|φ|ᵀ|K||φ| / λ, is large for the smooth lowest plate
      // modes (2.3e-7 for mode 1, 3.8e-8 for mode 2: they cancel K's large entries), and the
      // two backends sum in different orders: measured over five runs, mode 1 differs by
      // 2.6e-10..1.5e-9 (0.7 % of its bound), the others by < 2e-10. So 1e-9 plus 2 % of the
      // bound: 5.5e-9 for mode 1, 1.8e-9 for mode 2, 1.1e-9 for mode 3, below what SLEPc's
      // σ + 1/θ gave (2.1e-8 and 3.7e-9 for modes 1 and 2, 7.7e-8 at the 0.3 Hz shift).
      const Vector a = serial.modes.col(i).cwiseAbs();
      const double bound = std::numeric_limits<double>::epsilon() *
                           a.dot(b.s.K.cwiseAbs() * a) / serial.eigenvalues(i);
      EXPECT_LT(std::abs(dist.eigenvalues(i) / serial.eigenvalues(i) - 1), 1e-9 + 0.02 * bound)
          << "mode " << i + 1 << " at shift " << shift_hz << " Hz";
    }
    EXPECT_EQ(dist.sturm_count, serial.sturm_count);
  }
}

/// Self-weight: f = M_full R_z g, reduced.
Matrix gravity_load(const Built& b) {
  const Matrix R = fem::rigid_body_modes(b.m.model.mesh, Vec3::Zero());
  return b.s.constraints.reduce_rhs(b.s.full.M * (R.col(2) * -9.81));
}

/// The serial static solve (run_static's CHOLMOD supernodal LLᵀ).
Vector cholmod_solve(const SparseMatrix& K, const Vector& f) {
  solver::CholmodSolver chol(solver::FactorKind::supernodal_llt);
  chol.analyze_pattern(K);
  EXPECT_EQ(chol.factorize(K), solver::FactorStatus::success);
  const Vector u = chol.solve(f);
  EXPECT_GT(u.norm(), 0.0);
  return u;
}

class Static : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(Static, DisplacementsEqualCholmod) {
  const auto& [which, ranks] = GetParam();
  const Built& b = model(which);
  const Matrix F = gravity_load(b);
  const Vector u = cholmod_solve(b.s.K, F.col(0));
  const Matrix direct = backend(b, ranks)->solve_static(F);
  EXPECT_LT((direct.col(0) - u).norm(), 1e-9 * u.norm());
}

INSTANTIATE_TEST_SUITE_P(PetscBackend, Static,
                         ::testing::Combine(::testing::Values("rig", "plate", "frame"),
                                            ::testing::Values(1, 2)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" +
                                  std::to_string(std::get<1>(info.param)) + "_ranks";
                         });

TEST(PetscBackend, CgWithGamgConvergesToTheDirectSolution) {
  const Built& b = model("plate");
  const Matrix F = gravity_load(b);
  const Vector u = cholmod_solve(b.s.K, F.col(0));
  const auto be = backend(b, 2, solver::StaticMethod::cg_gamg);
  const Matrix x = be->solve_static(F);
  EXPECT_LT((x.col(0) - u).norm(), 1e-6 * u.norm());
  EXPECT_GT(be->history().front().iterations, 1);  // it did iterate
}

TEST(PetscBackend, AFreePlateGivesItsSixRigidModesAndTheSerialElasticOnes) {
  // FV16 without its clamp: six zero eigenvalues below the automatic shift, then a repeated
  // pair at modes 12 and 13 that n = 12 cuts (the Sturm count sees 13; both keep 12).
  fem::Model free = model("plate").m.model;
  free.fixed.clear();
  const fem::System s = fem::reduced_system(free, fem::Constraints(free), 0, 0,
                                            fem::SystemParts::modal());
  solver::ModalOptions opt;
  opt.n_modes = 12;
  opt.dense_limit = 0;
  const solver::ModalResult serial = solver::solve_modes(s.K, s.M, opt);
  solver::ProcessLaunch launch;
  launch.ranks = 2;
  launch.worker = TMDFE_PETSC_WORKER;
  launch.launcher = TMDFE_MPIRUN;
  launch.workdir = fs::path(::testing::TempDir()) / ("tmdfe_petsc_free_" + std::to_string(::getpid()));
  solver::PetscProcessSolver be(fem::serialize_model(free), s.K.rows(),
                                solver::StaticMethod::direct, launch);
  const solver::ModalResult dist = be.solve_modes(opt);
  ASSERT_EQ(serial.status, solver::ModalStatus::success) << serial.message;
  ASSERT_EQ(dist.status, solver::ModalStatus::success) << dist.message;
  ASSERT_EQ(dist.eigenvalues.size(), 12);
  ASSERT_EQ(serial.eigenvalues.size(), 12);
  EXPECT_EQ(dist.sturm_count, serial.sturm_count);
  EXPECT_EQ(dist.sturm_count, 13);
  const double elastic = serial.eigenvalues(6);
  for (Index i = 0; i < 6; ++i) {
    EXPECT_LT(std::abs(dist.eigenvalues(i)), 1e-9 * elastic) << "rigid mode " << i + 1;
  }
  for (Index i = 6; i < 12; ++i) {
    EXPECT_LT(std::abs(dist.eigenvalues(i) / serial.eigenvalues(i) - 1), 1e-9) << "mode " << i + 1;
    EXPECT_LT(dist.relative_residuals(i), 1e-8) << "mode " << i + 1;
  }
}

TEST(PetscBackend, AMechanismIsANumericalErrorNotANumber) {
  // The plate without its clamp: K is singular (six rigid-body motions).
  fem::Model free = model("plate").m.model;
  free.fixed.clear();
  const fem::Constraints con(free);
  const fem::System s = fem::reduced_system(free, con, 0, 0, fem::SystemParts::modal());
  solver::ProcessLaunch launch;
  launch.ranks = 2;
  launch.worker = TMDFE_PETSC_WORKER;
  launch.launcher = TMDFE_MPIRUN;
  launch.workdir = fs::path(::testing::TempDir()) / ("tmdfe_petsc_mech_" + std::to_string(::getpid()));
  solver::PetscProcessSolver be(fem::serialize_model(free), s.K.rows(),
                                solver::StaticMethod::direct, launch);
  const Matrix F = Matrix::Ones(s.K.rows(), 1);
  try {
    be.solve_static(F);
    ADD_FAILURE() << "a singular K solved";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("could not be factorised"), std::string::npos) << e.what();
  }
}

TEST(PetscBackend, ADifferentModelOnTheRanksIsRefused) {
  const Built& b = model("frame");
  solver::ProcessLaunch launch;
  launch.worker = TMDFE_PETSC_WORKER;
  launch.launcher = TMDFE_MPIRUN;
  launch.workdir = fs::path(::testing::TempDir()) / ("tmdfe_petsc_bad_" + std::to_string(::getpid()));
  solver::PetscProcessSolver be(fem::serialize_model(b.m.model), b.s.K.rows() + 1,
                                solver::StaticMethod::direct, launch);
  solver::ModalOptions opt;
  EXPECT_THROW(be.solve_modes(opt), NumericalError);
}

}  // namespace
}  // namespace tmdfe
