#include "solver/petsc/petsc_backend.h"

#include <petscksp.h>
#include <petscmat.h>
#include <slepceps.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace tmdfe::solver::petsc {

namespace {

void check(PetscErrorCode ierr, const char* what) {
  if (ierr == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(ierr, &text, nullptr);
  throw std::runtime_error(std::string(what) + " failed: PETSc error " + std::to_string(ierr) +
                           (text ? std::string(" (") + text + ")" : std::string()));
}
#define TMDFE_PETSC(call) check((call), #call)

MPI_Comm world() { return PETSC_COMM_WORLD; }

// The constants of the serial solver's shifts and checks (solver/modal_solver.cpp), so that
// both backends compute and check the same modes: the automatic shift −kScale·λ_ref, the
// Sturm shift λ_n(1 + kSturmRel) + kScale·λ_ref, the rigid-mode residual scale kRigid.
constexpr double kScale = 1e-12;
constexpr double kSturmRel = 1e-6;
constexpr double kRigid = 1e-8;
constexpr int kMaxSturmRetries = 4;  // singular K − σM: σ moved by one step each time
constexpr int kMaxRounds = 4;        // Sturm count above the modes found: solve again for more

/// One PETSc object destroyed at scope exit.
template <class T, PetscErrorCode (*Destroy)(T*)>
struct Owned {
  T h = nullptr;
  Owned() = default;
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() {
    if (h) Destroy(&h);
  }
  T* operator&() { return &h; }  // NOLINT(google-runtime-operator): PETSc's out-parameters
  operator T() const { return h; }  // NOLINT(google-explicit-constructor)
};
using OwnedMat = Owned<Mat, MatDestroy>;
using OwnedVec = Owned<Vec, VecDestroy>;
using OwnedKsp = Owned<KSP, KSPDestroy>;
using OwnedEps = Owned<EPS, EPSDestroy>;
using OwnedIs = Owned<IS, ISDestroy>;
using OwnedScatter = Owned<VecScatter, VecScatterDestroy>;
using OwnedPart = Owned<MatPartitioning, MatPartitioningDestroy>;
using OwnedNullSpace = Owned<MatNullSpace, MatNullSpaceDestroy>;

}  // namespace

// ---------------------------------------------------------------------------------------
Session::Session() {
  TMDFE_PETSC(SlepcInitialize(nullptr, nullptr, nullptr, nullptr));
  MPI_Comm_rank(world(), &rank_);
  MPI_Comm_size(world(), &size_);
}

Session::~Session() { SlepcFinalize(); }

std::string Session::versions() {
  char p[256] = {0}, s[256] = {0};
  PetscGetVersion(p, sizeof p);
  SlepcGetVersion(s, sizeof s);
  // "Petsc Release Version 3.18.5, ..." → "PETSc 3.18.5"
  const auto number = [](const std::string& t) {
    const auto at = t.find("Version ");
    if (at == std::string::npos) return t;
    const auto end = t.find(',', at);
    return t.substr(at + 8, end == std::string::npos ? std::string::npos : end - at - 8);
  };
  return "PETSc " + number(p) + " / SLEPc " + number(s);
}

void broadcast(std::string& bytes) {
  unsigned long long n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, world());
  bytes.resize(n);
  // in pieces below 2 GiB (MPI counts are int)
  constexpr std::size_t kPiece = std::size_t{1} << 30;
  for (std::size_t at = 0; at < n; at += kPiece) {
    const int len = static_cast<int>(std::min<std::size_t>(kPiece, n - at));
    MPI_Bcast(bytes.data() + at, len, MPI_BYTE, 0, world());
  }
}

std::vector<std::string> gather(const std::string& mine) {
  int rank = 0, size = 1;
  MPI_Comm_rank(world(), &rank);
  MPI_Comm_size(world(), &size);
  const int n = static_cast<int>(mine.size());
  std::vector<int> sizes(static_cast<std::size_t>(size)), offsets(sizes.size() + 1, 0);
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, world());
  std::partial_sum(sizes.begin(), sizes.end(), offsets.begin() + 1);
  std::string all(rank == 0 ? static_cast<std::size_t>(offsets.back()) : 0, '\0');
  MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), sizes.data(), offsets.data(), MPI_BYTE, 0,
              world());
  std::vector<std::string> out;
  if (rank == 0) {
    for (int r = 0; r < size; ++r) {
      out.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                               static_cast<std::size_t>(sizes[static_cast<std::size_t>(r)])));
    }
  }
  return out;
}

void abort_all(int code) {
  MPI_Abort(world(), code);
  std::abort();  // MPI_Abort does not return
}

std::vector<int> partition_graph(const std::vector<Index>& offsets,
                                 const std::vector<Index>& adjacency) {
  int rank = 0, size = 1;
  MPI_Comm_rank(world(), &rank);
  MPI_Comm_size(world(), &size);
  const Index n = static_cast<Index>(offsets.size()) - 1;
  if (size == 1 || n == 0) return std::vector<int>(static_cast<std::size_t>(std::max<Index>(n, 0)), 0);
  // This rank hands the partitioner a contiguous block of the vertices.
  const Index lo = n * rank / size, hi = n * (rank + 1) / size;
  const Index nnz = offsets[static_cast<std::size_t>(hi)] - offsets[static_cast<std::size_t>(lo)];
  PetscInt *ia = nullptr, *ja = nullptr;  // MatCreateMPIAdj takes them over (PetscFree)
  TMDFE_PETSC(PetscMalloc1(hi - lo + 1, &ia));
  TMDFE_PETSC(PetscMalloc1(std::max<Index>(nnz, 1), &ja));
  for (Index i = lo; i <= hi; ++i) {
    ia[i - lo] = static_cast<PetscInt>(offsets[static_cast<std::size_t>(i)] -
                                       offsets[static_cast<std::size_t>(lo)]);
  }
  for (Index k = 0; k < nnz; ++k) {
    ja[k] = static_cast<PetscInt>(
        adjacency[static_cast<std::size_t>(offsets[static_cast<std::size_t>(lo)] + k)]);
  }
  OwnedMat adj;
  TMDFE_PETSC(MatCreateMPIAdj(world(), static_cast<PetscInt>(hi - lo), static_cast<PetscInt>(n),
                              ia, ja, nullptr, &adj));
  OwnedPart part;
  TMDFE_PETSC(MatPartitioningCreate(world(), &part));
  TMDFE_PETSC(MatPartitioningSetAdjacency(part, adj));
  TMDFE_PETSC(MatPartitioningSetFromOptions(part));
  OwnedIs is;
  TMDFE_PETSC(MatPartitioningApply(part, &is));
  const PetscInt* idx = nullptr;
  TMDFE_PETSC(ISGetIndices(is, &idx));
  std::vector<int> mine(static_cast<std::size_t>(hi - lo));
  for (Index i = 0; i < hi - lo; ++i) mine[static_cast<std::size_t>(i)] = static_cast<int>(idx[i]);
  TMDFE_PETSC(ISRestoreIndices(is, &idx));
  std::vector<int> counts(static_cast<std::size_t>(size)), displs(counts.size());
  for (int r = 0; r < size; ++r) {
    displs[static_cast<std::size_t>(r)] = static_cast<int>(n * r / size);
    counts[static_cast<std::size_t>(r)] = static_cast<int>(n * (r + 1) / size - n * r / size);
  }
  std::vector<int> all(static_cast<std::size_t>(n));
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_INT, all.data(), counts.data(),
                 displs.data(), MPI_INT, world());
  return all;
}

// ---------------------------------------------------------------------------------------
namespace {

/// Eigenpairs copied out of an EPS (which is then destroyed with its factor), ascending.
struct Pairs {
  std::vector<double> lambda;
  std::vector<Vec> vecs;
  Pairs() = default;
  Pairs(const Pairs&) = delete;
  Pairs& operator=(const Pairs&) = delete;
  ~Pairs() {
    for (Vec& v : vecs) VecDestroy(&v);
  }
};

/// What one EPS solve is asked for: the lowest `nev` from the target `sigma`, or (band) all
/// in [lo, hi) by spectrum slicing.
struct EpsRequest {
  bool band = false;
  double sigma = 0, lo = 0, hi = 0;
  Index nev = 0;
  double tolerance = 1e-10;
  int max_iterations = 1000;
};

/// An EPS on K, M: Krylov–Schur, shift-and-invert on a MUMPS LDLᵀ, PETSc options applied.
void configure(EPS eps, Mat K, Mat M, const EpsRequest& q) {
  TMDFE_PETSC(EPSSetOperators(eps, K, M));
  TMDFE_PETSC(EPSSetProblemType(eps, EPS_GHEP));
  TMDFE_PETSC(EPSSetType(eps, EPSKRYLOVSCHUR));
  ST st = nullptr;
  TMDFE_PETSC(EPSGetST(eps, &st));
  TMDFE_PETSC(STSetType(st, STSINVERT));
  TMDFE_PETSC(STSetMatStructure(st, SAME_NONZERO_PATTERN));
  KSP ksp = nullptr;
  TMDFE_PETSC(STGetKSP(st, &ksp));
  TMDFE_PETSC(KSPSetType(ksp, KSPPREONLY));
  PC pc = nullptr;
  TMDFE_PETSC(KSPGetPC(ksp, &pc));
  TMDFE_PETSC(PCSetType(pc, PCCHOLESKY));
  TMDFE_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  if (q.band) {
    // Spectrum slicing finds its slices by inertia: MUMPS needs ICNTL(13) = 1 (no ScaLAPACK
    // root) on several ranks, and ICNTL(24) = 1 for the zero count.
    TMDFE_PETSC(PetscOptionsSetValue(nullptr, "-st_mat_mumps_icntl_13", "1"));
    TMDFE_PETSC(PetscOptionsSetValue(nullptr, "-st_mat_mumps_icntl_24", "1"));
    TMDFE_PETSC(EPSSetWhichEigenpairs(eps, EPS_ALL));
    TMDFE_PETSC(EPSSetInterval(eps, q.lo, q.hi));
  } else {
    TMDFE_PETSC(EPSSetTarget(eps, q.sigma));
    TMDFE_PETSC(EPSSetWhichEigenpairs(eps, EPS_TARGET_MAGNITUDE));
    TMDFE_PETSC(EPSSetDimensions(eps, static_cast<PetscInt>(q.nev), PETSC_DEFAULT, PETSC_DEFAULT));
  }
  TMDFE_PETSC(EPSSetTolerances(eps, q.tolerance, q.max_iterations));
  TMDFE_PETSC(EPSSetFromOptions(eps));
}

}  // namespace

struct Problem::Impl {
  OwnedMat K, M;
  std::vector<Index> row;  ///< PETSc row of each reduced DOF
  Index n = 0;
  PetscInt lo = 0, hi = 0;
  OwnedScatter to_zero;  ///< a distributed vector onto rank 0
  OwnedVec on_zero;
  double factor_entries = 0;
  int rank = 0;

  /// The rows each rank's part puts into each PETSc row, diagonal block (columns of the row's
  /// owner) and off-diagonal block apart, summed on the row's owner: an upper bound of the
  /// row's nonzeros (an entry two ranks share is counted twice), as MatMPIAIJ preallocates.
  void count_rows(const SparseMatrix& part, Index n_local, std::vector<PetscInt>& d,
                  std::vector<PetscInt>& o) const {
    int size = 1;
    MPI_Comm_size(world(), &size);
    std::vector<int> locals(static_cast<std::size_t>(size));
    const int mine = static_cast<int>(n_local);
    MPI_Allgather(&mine, 1, MPI_INT, locals.data(), 1, MPI_INT, world());
    std::vector<int> owner(static_cast<std::size_t>(n));
    for (std::size_t r = 0, at = 0; r < locals.size(); ++r) {
      for (int k = 0; k < locals[r]; ++k) owner[at++] = static_cast<int>(r);
    }
    std::vector<PetscInt> d_all(static_cast<std::size_t>(n), 0), o_all(d_all.size(), 0);
    for (Index j = 0; j < part.outerSize(); ++j) {
      const int oc = owner[static_cast<std::size_t>(row[static_cast<std::size_t>(j)])];
      for (SparseMatrix::InnerIterator it(part, j); it; ++it) {
        const auto pr = static_cast<std::size_t>(row[static_cast<std::size_t>(it.row())]);
        ++(owner[pr] == oc ? d_all : o_all)[pr];
      }
    }
    const auto here = static_cast<std::size_t>(locals[static_cast<std::size_t>(rank)]);
    d.assign(std::max<std::size_t>(here, 1), 0);
    o.assign(d.size(), 0);
    MPI_Reduce_scatter(d_all.data(), d.data(), locals.data(), MPIU_INT, MPI_SUM, world());
    MPI_Reduce_scatter(o_all.data(), o.data(), locals.data(), MPIU_INT, MPI_SUM, world());
    for (std::size_t i = 0; i < here; ++i) {
      d[i] = std::min<PetscInt>(d[i], static_cast<PetscInt>(here));
      o[i] = std::min<PetscInt>(o[i], static_cast<PetscInt>(n - static_cast<Index>(here)));
    }
  }

  /// The PETSc matrix of every rank's part (summed where partitions share a node), inserted
  /// column by column with MatSetValues into the preallocation of count_rows. The COO route it
  /// replaces held 16 B per triplet and as much again in PETSc's COO maps (measured on 1 rank,
  /// FV16 408 × 408: the rank's assembly 17.7 → 9.3 s; 128 × 128: resident after K and M
  /// 540 → 302 MiB; the peak, in the solve, about the same).
  void build(OwnedMat& A, const SparseMatrix& part, Index n_local, const std::vector<PetscInt>& d,
             const std::vector<PetscInt>& o) {
    TMDFE_PETSC(MatCreate(world(), &A));
    TMDFE_PETSC(MatSetSizes(A, static_cast<PetscInt>(n_local), static_cast<PetscInt>(n_local),
                            static_cast<PetscInt>(n), static_cast<PetscInt>(n)));
    TMDFE_PETSC(MatSetType(A, MATAIJ));
    TMDFE_PETSC(MatSeqAIJSetPreallocation(A, 0, d.data()));  // the one of the two that applies
    TMDFE_PETSC(MatMPIAIJSetPreallocation(A, 0, d.data(), 0, o.data()));
    std::vector<PetscInt> rows;
    std::vector<PetscScalar> values;
    for (Index j = 0; j < part.outerSize(); ++j) {
      rows.clear();
      values.clear();
      for (SparseMatrix::InnerIterator it(part, j); it; ++it) {
        rows.push_back(static_cast<PetscInt>(row[static_cast<std::size_t>(it.row())]));
        values.push_back(it.value());
      }
      if (rows.empty()) continue;
      const auto col = static_cast<PetscInt>(row[static_cast<std::size_t>(j)]);
      TMDFE_PETSC(MatSetValues(A, static_cast<PetscInt>(rows.size()), rows.data(), 1, &col,
                               values.data(), ADD_VALUES));
    }
    TMDFE_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
    TMDFE_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
    TMDFE_PETSC(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE));
    TMDFE_PETSC(MatSetOption(A, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
  }

  /// The reduced-numbering vector of a distributed one, on rank 0 (empty elsewhere).
  Vector gather(Vec x) {
    TMDFE_PETSC(VecScatterBegin(to_zero, x, on_zero, INSERT_VALUES, SCATTER_FORWARD));
    TMDFE_PETSC(VecScatterEnd(to_zero, x, on_zero, INSERT_VALUES, SCATTER_FORWARD));
    Vector out;
    if (rank == 0) {
      const PetscScalar* a = nullptr;
      TMDFE_PETSC(VecGetArrayRead(on_zero, &a));
      out.resize(n);
      for (Index i = 0; i < n; ++i) out(i) = a[row[static_cast<std::size_t>(i)]];
      TMDFE_PETSC(VecRestoreArrayRead(on_zero, &a));
    }
    return out;
  }

  /// This rank's rows of a whole reduced-numbering vector into x.
  void scatter(const double* whole, Vec x) {
    PetscScalar* a = nullptr;
    TMDFE_PETSC(VecGetArray(x, &a));
    for (Index i = 0; i < n; ++i) {
      const Index r = row[static_cast<std::size_t>(i)];
      if (r >= lo && r < hi) a[r - lo] = whole[i];
    }
    TMDFE_PETSC(VecRestoreArray(x, &a));
  }

  /// Median of K_ii/M_ii over the DOFs with both positive (the serial solver's λ_ref).
  double lambda_ref() {
    OwnedVec k, m;
    TMDFE_PETSC(MatCreateVecs(K, &k, &m));
    TMDFE_PETSC(MatGetDiagonal(K, k));
    TMDFE_PETSC(MatGetDiagonal(M, m));
    const Vector kd = gather(k), md = gather(m);
    double ref = 0;
    if (rank == 0) {
      std::vector<double> ratio;
      for (Index i = 0; i < n; ++i) {
        if (kd(i) > 0 && md(i) > 0) ratio.push_back(kd(i) / md(i));
      }
      if (!ratio.empty()) {
        auto mid = ratio.begin() + static_cast<std::ptrdiff_t>(ratio.size() / 2);
        std::nth_element(ratio.begin(), mid, ratio.end());
        ref = *mid;
      }
    }
    MPI_Bcast(&ref, 1, MPI_DOUBLE, 0, world());
    return ref;
  }

  /// A MUMPS Cholesky (LDLᵀ) preconditioner on `pc` for operator A, with ICNTL(13) = 1 when
  /// the inertia is wanted.
  static void mumps(PC pc, bool inertia) {
    TMDFE_PETSC(PCSetType(pc, PCCHOLESKY));
    TMDFE_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
    TMDFE_PETSC(PCFactorSetUpMatSolverType(pc));
    Mat F = nullptr;
    TMDFE_PETSC(PCFactorGetMatrix(pc, &F));
    // Null pivots detected and counted (INFOG(28); MatGetInertia's zero count): without it
    // MUMPS factorises a singular K with tiny pivots and returns a huge wrong solution.
    TMDFE_PETSC(MatMumpsSetIcntl(F, 24, 1));
    if (inertia) TMDFE_PETSC(MatMumpsSetIcntl(F, 13, 1));  // no ScaLAPACK root: all ranks
  }

  /// MUMPS' count of null pivots in the factor of `pc` (INFOG(28)).
  static PetscInt null_pivots(PC pc) {
    Mat F = nullptr;
    TMDFE_PETSC(PCFactorGetMatrix(pc, &F));
    PetscInt v = 0;
    TMDFE_PETSC(MatMumpsGetInfog(F, 28, &v));
    return v;
  }

  double read_factor_entries(PC pc) {
    Mat F = nullptr;
    TMDFE_PETSC(PCFactorGetMatrix(pc, &F));
    PetscInt e = 0;
    TMDFE_PETSC(MatMumpsGetInfo(F, 9, &e));
    return e < 0 ? -1e6 * static_cast<double>(e) : static_cast<double>(e);
  }

  /// Eigenvalues below σ (the inertia of K − σM), −1 when K − σM is singular there.
  Index count_below(double sigma, int& n_fact) {
    OwnedMat A;
    TMDFE_PETSC(MatDuplicate(K, MAT_COPY_VALUES, &A));
    TMDFE_PETSC(MatAXPY(A, -sigma, M, SAME_NONZERO_PATTERN));
    OwnedKsp ksp;
    TMDFE_PETSC(KSPCreate(world(), &ksp));
    TMDFE_PETSC(KSPSetOperators(ksp, A, A));
    TMDFE_PETSC(KSPSetType(ksp, KSPPREONLY));
    PC pc = nullptr;
    TMDFE_PETSC(KSPGetPC(ksp, &pc));
    mumps(pc, true);
    ++n_fact;
    if (PCSetUp(pc) != 0) return -1;
    PCFailedReason why = PC_NOERROR;
    TMDFE_PETSC(PCGetFailedReason(pc, &why));
    if (why != PC_NOERROR) return -1;
    Mat F = nullptr;
    TMDFE_PETSC(PCFactorGetMatrix(pc, &F));
    PetscInt neg = 0, zero = 0, pos = 0;
    TMDFE_PETSC(MatGetInertia(F, &neg, &zero, &pos));
    factor_entries = std::max(factor_entries, read_factor_entries(pc));
    return zero > 0 ? -1 : static_cast<Index>(neg);
  }

  bool eigen_solve(const EpsRequest& q, ModalResult& res, Pairs& out);
  ModalResult solve_band(const ModalOptions& opts, double lambda_ref, ModalResult res);
  void set_near_null_space(const Matrix& near_null, std::vector<Vec>& basis,
                           OwnedNullSpace& nsp);
  void finish(Pairs& pairs, const std::vector<std::size_t>& keep, double lambda_ref,
              ModalResult& res);

  /// count_below, with σ moved by `step` off a singular shift (up to kMaxSturmRetries).
  Index count_nudged(double& sigma, double step, int& n_fact) {
    for (int t = 0; t < kMaxSturmRetries; ++t, sigma += step) {
      const Index c = count_below(sigma, n_fact);
      if (c >= 0) return c;
    }
    return -1;
  }
};

Problem::Problem(const SparseMatrix& K_part, const SparseMatrix& M_part,
                 std::vector<Index> petsc_row, Index n_local)
    : impl_(std::make_unique<Impl>()) {
  Impl& p = *impl_;
  MPI_Comm_rank(world(), &p.rank);
  p.row = std::move(petsc_row);
  p.n = K_part.rows();
  // K and M share their pattern (fem::assemble_reduced builds both on one), so one count
  // preallocates both; an entry beyond it would be PETSc's new-nonzero error, not a slow path.
  std::vector<PetscInt> d, o;
  p.count_rows(K_part, n_local, d, o);
  p.build(p.K, K_part, n_local, d, o);
  p.build(p.M, M_part, n_local, d, o);
  TMDFE_PETSC(MatGetOwnershipRange(p.K, &p.lo, &p.hi));
  OwnedVec x;
  TMDFE_PETSC(MatCreateVecs(p.K, &x, nullptr));
  TMDFE_PETSC(VecScatterCreateToZero(x, &p.to_zero, &p.on_zero));
}

Problem::~Problem() = default;

Index Problem::local_nonzeros() const {
  MatInfo info;
  check(MatGetInfo(impl_->K, MAT_LOCAL, &info), "MatGetInfo");
  return static_cast<Index>(info.nz_used);
}

double Problem::factor_entries() const { return impl_->factor_entries; }


/// One EPS solve into `out` (ascending); the EPS and its factor are freed before returning,
/// so that a Sturm factorisation never coexists with it (the serial solver does the same: it
/// halves the peak memory). False with res.status set on failure.
bool Problem::Impl::eigen_solve(const EpsRequest& q, ModalResult& res, Pairs& out) {
  OwnedEps eps;
  TMDFE_PETSC(EPSCreate(world(), &eps));
  configure(eps, K, M, q);
  Stopwatch w;
  const PetscErrorCode e = EPSSolve(eps);
  w.add_to(res.timings.lanczos);
  ++res.n_factorizations;
  if (e != 0) {
    res.status = ModalStatus::factorization_failed;
    res.message = "SLEPc EPSSolve failed (PETSc error " + std::to_string(e) +
                  "): K - sigma*M could not be factorised at sigma = " + std::to_string(q.sigma);
    return false;
  }
  PetscInt its = 0, nconv = 0;
  TMDFE_PETSC(EPSGetIterationNumber(eps, &its));
  TMDFE_PETSC(EPSGetConverged(eps, &nconv));
  res.n_iterations += static_cast<int>(its);
  if (!q.band && nconv < q.nev) {
    res.status = ModalStatus::not_converged;
    res.message = "SLEPc converged " + std::to_string(nconv) + " of " + std::to_string(q.nev) +
                  " modes in " + std::to_string(its) + " iterations";
    return false;
  }
  if (!q.band) {
    ST st = nullptr;
    KSP ksp = nullptr;
    PC pc = nullptr;
    TMDFE_PETSC(EPSGetST(eps, &st));
    TMDFE_PETSC(STGetKSP(st, &ksp));
    TMDFE_PETSC(KSPGetPC(ksp, &pc));
    factor_entries = std::max(factor_entries, read_factor_entries(pc));
  }
  std::vector<std::pair<double, PetscInt>> order;
  for (PetscInt i = 0; i < nconv; ++i) {
    PetscScalar kr = 0, ki = 0;
    TMDFE_PETSC(EPSGetEigenvalue(eps, i, &kr, &ki));
    order.emplace_back(PetscRealPart(kr), i);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [l, i] : order) {
    Vec x = nullptr;
    TMDFE_PETSC(MatCreateVecs(K, &x, nullptr));
    out.vecs.push_back(x);
    TMDFE_PETSC(EPSGetEigenvector(eps, i, x, nullptr));
    out.lambda.push_back(l);
  }
  return true;
}

/// The kept pairs mass-normalised into `res`, with the serial residual measure
/// ‖Kφ − λMφ‖ / max(‖Kφ‖, |λ|‖Mφ‖) (λ_ref‖Mφ‖ for a numerically rigid mode); the modes on
/// rank 0 in the reduced numbering.
void Problem::Impl::finish(Pairs& pairs, const std::vector<std::size_t>& keep,
                           double lambda_ref, ModalResult& res) {
  Stopwatch w;
  const double two_pi = 2.0 * std::numbers::pi;
  const Index m = static_cast<Index>(keep.size());
  res.eigenvalues.resize(m);
  res.frequencies_hz.resize(m);
  res.relative_residuals.resize(m);
  if (rank == 0) res.modes.resize(n, m);
  OwnedVec Kx, Mx;
  TMDFE_PETSC(MatCreateVecs(K, &Kx, &Mx));
  for (Index c = 0; c < m; ++c) {
    const std::size_t j = keep[static_cast<std::size_t>(c)];
    Vec x = pairs.vecs[j];
    TMDFE_PETSC(MatMult(M, x, Mx));
    PetscScalar xmx = 0;
    TMDFE_PETSC(VecDot(x, Mx, &xmx));
    const double s = 1.0 / std::sqrt(std::abs(PetscRealPart(xmx)));
    TMDFE_PETSC(VecScale(x, s));
    TMDFE_PETSC(VecScale(Mx, s));
    TMDFE_PETSC(MatMult(K, x, Kx));
    // The Rayleigh quotient φᵀKφ (φᵀMφ = 1) on the assembled K and M, as the serial solver's
    // purification takes it: its error is second order in the mode's. SLEPc's σ + 1/θ carries
    // the round-off of the factor of K − σM, an absolute error of the same size for every mode
    // that changes with σ (measured, FV16 128 × 128: +1.5e-7, +8e-8, −5e-7 rad²/s² at three
    // shifts, 2e-8..8e-8 of λ₁; the Rayleigh quotients agree with the serial ones to 1e-9).
    PetscScalar xkx = 0;
    TMDFE_PETSC(VecDot(x, Kx, &xkx));
    const double l = PetscRealPart(xkx);
    PetscReal k_norm = 0, m_norm = 0, r_norm = 0;
    TMDFE_PETSC(VecNorm(Kx, NORM_2, &k_norm));
    TMDFE_PETSC(VecNorm(Mx, NORM_2, &m_norm));
    TMDFE_PETSC(VecAXPY(Kx, -l, Mx));  // Kφ − λMφ
    TMDFE_PETSC(VecNorm(Kx, NORM_2, &r_norm));
    double denom = std::max<double>(k_norm, std::abs(l) * m_norm);
    if (k_norm < kRigid * lambda_ref * m_norm) denom = lambda_ref * m_norm;
    res.relative_residuals(c) = denom > 0 ? r_norm / denom : r_norm;
    res.eigenvalues(c) = l;
    res.frequencies_hz(c) = std::copysign(std::sqrt(std::abs(l)), l) / two_pi;
    const Vector v = gather(x);
    if (rank == 0) res.modes.col(c) = v;
  }
  w.add_to(res.timings.residuals);
}

/// All modes in [λ_lo, λ_hi) of the band in `opts`: the Sturm counts at the edges first
/// (N(λ_hi) − N(λ_lo) modes), then SLEPc's spectrum slicing, compared with them.
ModalResult Problem::Impl::solve_band(const ModalOptions& opts, double lambda_ref,
                                      ModalResult res) {
  const double two_pi = 2.0 * std::numbers::pi;
  EpsRequest q;
  q.band = true;
  q.tolerance = opts.tolerance;
  q.max_iterations = opts.max_iterations;
  q.lo = -kScale * lambda_ref;
  q.hi = std::pow(two_pi * opts.band_hz_max, 2);
  const bool has_lo = opts.band_hz_min > 0;
  if (has_lo) q.lo = std::pow(two_pi * opts.band_hz_min, 2);
  int n_fact = 0;
  Stopwatch w;
  const Index n_hi = count_nudged(q.hi, kSturmRel * q.hi + kScale * lambda_ref, n_fact);
  const Index n_lo = has_lo ? count_nudged(q.lo, -kSturmRel * q.lo, n_fact) : 0;
  w.add_to(res.timings.sturm);
  res.n_factorizations = n_fact;
  if (n_hi < 0 || n_lo < 0) {
    res.status = ModalStatus::factorization_failed;
    res.message = "K - sigma*M is singular at a band edge at four shifts";
    return res;
  }
  res.sturm_count = n_hi - n_lo;
  res.sturm_shift = q.hi;
  res.shift_used = q.sigma = q.lo;
  if (res.sturm_count == 0) {
    res.sturm_expected = 0;
    return res;
  }
  Pairs pairs;
  if (!eigen_solve(q, res, pairs)) return res;
  std::vector<std::size_t> keep;
  for (std::size_t j = 0; j < pairs.lambda.size(); ++j) {
    if (pairs.lambda[j] >= q.lo && pairs.lambda[j] < q.hi) keep.push_back(j);
  }
  res.sturm_expected = static_cast<Index>(keep.size());
  if (res.sturm_expected != res.sturm_count) {
    res.status = ModalStatus::missed_modes;
    res.message = "computed " + std::to_string(res.sturm_expected) +
                  " modes in the band but the Sturm count is " + std::to_string(res.sturm_count);
  }
  finish(pairs, keep, lambda_ref, res);
  return res;
}

ModalResult Problem::solve_modes(const ModalOptions& opts) {
  Impl& p = *impl_;
  ModalResult res;
  res.method =
      "SLEPc Krylov-Schur shift-and-invert on a MUMPS LDL^T of K - sigma*M (PETSc, MPI)";
  const double lambda_ref = p.lambda_ref();
  if (opts.band_hz_max > 0) return p.solve_band(opts, lambda_ref, std::move(res));
  EpsRequest q;
  q.tolerance = opts.tolerance;
  q.max_iterations = opts.max_iterations;
  const Index n_req = std::min<Index>(opts.n_modes, p.n - 1);
  q.sigma = std::isfinite(opts.shift) ? opts.shift : -kScale * lambda_ref;
  int n_fact = 0;
  Pairs pairs;
  std::vector<std::size_t> keep;
  res.shift_used = q.sigma;
  q.nev = n_req;
  for (int round = 0; round < kMaxRounds; ++round) {
    Pairs found;
    if (!p.eigen_solve(q, res, found)) return res;
    std::swap(pairs.lambda, found.lambda);
    std::swap(pairs.vecs, found.vecs);
    // Sturm check just above λ_n: every eigenvalue below σ_c must have been computed.
    Stopwatch w;
    const double lambda_n = pairs.lambda[static_cast<std::size_t>(n_req - 1)];
    double sigma_c = lambda_n + kSturmRel * std::abs(lambda_n) + kScale * lambda_ref;
    const double step = kSturmRel * std::abs(sigma_c) + kScale * lambda_ref;
    const Index count = p.count_nudged(sigma_c, step, n_fact);
    w.add_to(res.timings.sturm);
    res.n_factorizations += n_fact;
    n_fact = 0;
    if (count < 0) {
      res.status = ModalStatus::factorization_failed;
      res.message = "K - sigma*M is singular at four Sturm shifts near " + std::to_string(sigma_c);
      return res;
    }
    res.sturm_count = count;
    res.sturm_shift = sigma_c;
    res.sturm_expected = static_cast<Index>(std::count_if(
        pairs.lambda.begin(), pairs.lambda.end(), [&](double l) { return l < sigma_c; }));
    const Index need = count - res.sturm_expected;
    if (need == 0) break;
    if (need < 0 || round + 1 == kMaxRounds) {
      std::ostringstream msg;
      msg << "computed " << res.sturm_expected << " modes below " << sigma_c
          << " rad^2/s^2 but the Sturm count is " << count;
      res.status = ModalStatus::missed_modes;
      res.message = msg.str();
      break;
    }
    q.nev = static_cast<Index>(pairs.lambda.size()) + need + std::max<Index>(2, need / 2);
  }
  // The lowest n_req, as the serial solver keeps (a repeated λ_n cut by n: the Sturm check
  // counts the members found beyond it, the result holds n_req).
  for (std::size_t j = 0; j < pairs.lambda.size() && static_cast<Index>(j) < n_req; ++j) {
    keep.push_back(j);
  }
  p.finish(pairs, keep, lambda_ref, res);
  return res;
}

/// GAMG's near-null space on K: the columns of `near_null` (reduced numbering), orthonormalised
/// by modified Gram–Schmidt, a column the supports remove entirely dropped. `basis` and `nsp`
/// own the vectors and the space.
void Problem::Impl::set_near_null_space(const Matrix& near_null, std::vector<Vec>& basis,
                                        OwnedNullSpace& nsp) {
  for (Index c = 0; c < near_null.cols(); ++c) {
    Vec v = nullptr;
    TMDFE_PETSC(MatCreateVecs(K, &v, nullptr));
    basis.push_back(v);
    scatter(near_null.col(c).data(), v);
    for (std::size_t k = 0; k + 1 < basis.size(); ++k) {
      PetscScalar d = 0;
      TMDFE_PETSC(VecDot(v, basis[k], &d));
      TMDFE_PETSC(VecAXPY(v, -d, basis[k]));
    }
    PetscReal nrm = 0;
    TMDFE_PETSC(VecNormalize(v, &nrm));
    if (!(nrm > 1e-12)) {
      VecDestroy(&basis.back());
      basis.pop_back();
    }
  }
  if (basis.empty()) return;
  TMDFE_PETSC(MatNullSpaceCreate(world(), PETSC_FALSE, static_cast<PetscInt>(basis.size()),
                                 basis.data(), &nsp));
  TMDFE_PETSC(MatSetNearNullSpace(K, nsp));
}

Matrix Problem::solve_static(const Matrix& F, StaticMethod method, double tolerance,
                             const Matrix& near_null, int& iterations) {
  Impl& p = *impl_;
  OwnedKsp ksp;
  TMDFE_PETSC(KSPCreate(world(), &ksp));
  TMDFE_PETSC(KSPSetOperators(ksp, p.K, p.K));
  TMDFE_PETSC(KSPSetOptionsPrefix(ksp, "static_"));
  PC pc = nullptr;
  TMDFE_PETSC(KSPGetPC(ksp, &pc));
  OwnedNullSpace nsp;
  std::vector<Vec> basis;
  struct Cleanup {
    std::vector<Vec>& b;
    ~Cleanup() {
      for (Vec& v : b) VecDestroy(&v);
    }
  } cleanup{basis};
  if (method == StaticMethod::direct) {
    TMDFE_PETSC(KSPSetType(ksp, KSPPREONLY));
    Impl::mumps(pc, false);
  } else {
    TMDFE_PETSC(KSPSetType(ksp, KSPCG));
    TMDFE_PETSC(PCSetType(pc, PCGAMG));
    TMDFE_PETSC(KSPSetTolerances(ksp, tolerance, 0.0, PETSC_DEFAULT, 20000));
    p.set_near_null_space(near_null, basis, nsp);
  }
  TMDFE_PETSC(KSPSetFromOptions(ksp));
  if (KSPSetUp(ksp) != 0) throw std::runtime_error("K could not be factorised");
  PCFailedReason why = PC_NOERROR;
  TMDFE_PETSC(PCGetFailedReason(pc, &why));
  if (why != PC_NOERROR) {
    throw std::runtime_error("K could not be factorised (not positive definite: a mechanism)");
  }
  if (method == StaticMethod::direct) {
    p.factor_entries = p.read_factor_entries(pc);
    if (const PetscInt z = Impl::null_pivots(pc); z > 0) {
      throw std::runtime_error("K could not be factorised: MUMPS found " + std::to_string(z) +
                               " null pivots (not positive definite: a mechanism)");
    }
  }
  OwnedVec b, x;
  TMDFE_PETSC(MatCreateVecs(p.K, &x, &b));
  Matrix U(p.rank == 0 ? p.n : 0, F.cols());
  iterations = 0;
  for (Index c = 0; c < F.cols(); ++c) {
    p.scatter(F.col(c).data(), b);
    TMDFE_PETSC(KSPSolve(ksp, b, x));
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    TMDFE_PETSC(KSPGetConvergedReason(ksp, &reason));
    PetscInt its = 0;
    TMDFE_PETSC(KSPGetIterationNumber(ksp, &its));
    iterations = std::max(iterations, static_cast<int>(its));
    if (reason < 0) {
      throw std::runtime_error(
          method == StaticMethod::direct
              ? "K could not be factorised (not positive definite: a mechanism)"
              : "CG with GAMG did not converge (" + std::string(KSPConvergedReasons[reason]) +
                    " after " + std::to_string(its) + " iterations)");
    }
    const Vector u = p.gather(x);
    if (p.rank == 0) U.col(c) = u;
  }
  return U;
}

}  // namespace tmdfe::solver::petsc
