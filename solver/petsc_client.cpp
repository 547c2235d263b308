#include "solver/petsc_client.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "common/error.h"

extern char** environ;

namespace tmdfe::solver {

namespace fs = std::filesystem;

namespace {

/// Runs argv with the environment plus OpenMPI's settings for running as root and for more
/// ranks than cores (both harmless to other MPIs); the exit status.
int spawn(const std::vector<std::string>& args) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  env.emplace_back("OMPI_ALLOW_RUN_AS_ROOT=1");
  env.emplace_back("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1");
  env.emplace_back("OMPI_MCA_rmaps_base_oversubscribe=1");
  std::vector<char*> argv, envp;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), envp.data());
  if (rc != 0) {
    throw InputError("--backend petsc: cannot start '" + args[0] + "': " + std::strerror(rc) +
                     " (install openmpi-bin, or set TMDFE_MPIRUN to the MPI launcher)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

fs::path find_petsc_worker() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path w = self.parent_path() / "tmdfe-petsc";
  return fs::exists(w, ec) ? w : fs::path{};
}

PetscProcessSolver::PetscProcessSolver(std::string model, Index n_reduced,
                                       StaticMethod static_method, ProcessLaunch launch)
    : n_reduced_(n_reduced), static_method_(static_method), launch_(std::move(launch)) {
  fs::create_directories(launch_.workdir);
  model_path_ = launch_.workdir / "model.bin";
  write_exchange_file(model_path_, model);
  backend_ = "PETSc/SLEPc on " + std::to_string(launch_.ranks) + " MPI rank" +
             (launch_.ranks == 1 ? "" : "s");
}

PetscProcessSolver::~PetscProcessSolver() {
  std::error_code ec;
  fs::remove_all(launch_.workdir, ec);
}

std::string PetscProcessSolver::describe() const { return backend_; }

DistributedResult PetscProcessSolver::run(const DistributedJob& job) {
  const fs::path job_path = launch_.workdir / "job.bin";
  const fs::path result_path = launch_.workdir / "result.bin";
  write_exchange_file(job_path, encode_job(job));
  fs::remove(result_path);
  std::vector<std::string> args;
  std::istringstream words(launch_.launcher);
  for (std::string w; words >> w;) args.push_back(w);
  if (args.empty()) throw InputError("--backend petsc: the MPI launcher (TMDFE_MPIRUN) is empty");
  args.insert(args.end(), {"-np", std::to_string(launch_.ranks), launch_.worker.string(),
                           model_path_.string(), job_path.string(), result_path.string()});
  if (launch_.verbose) args.emplace_back("--verbose");
  const int rc = spawn(args);
  if (rc != 0 || !fs::exists(result_path)) {
    throw NumericalError("the PETSc backend failed (" + launch_.launcher + " -np " +
                         std::to_string(launch_.ranks) + " tmdfe-petsc exited with " +
                         std::to_string(rc) + "; its messages are above)");
  }
  DistributedResult r = decode_result(read_exchange_file(result_path));
  backend_ = r.backend;
  // The history keeps the figures only: the modes and the solution are moved out and back.
  Matrix modes = std::move(r.modal.modes), solution = std::move(r.solution);
  history_.push_back(r);
  r.modal.modes = std::move(modes);
  r.solution = std::move(solution);
  return r;
}

ModalResult PetscProcessSolver::solve_modes(const ModalOptions& opts) {
  DistributedJob job;
  job.kind = JobKind::modal;
  job.n_reduced = n_reduced_;
  job.modal = opts;
  DistributedResult r = run(job);
  if (r.status != 0) throw NumericalError("PETSc backend: " + r.message);
  return std::move(r.modal);
}

Matrix PetscProcessSolver::solve_static(const Matrix& F) {
  DistributedJob job;
  job.kind = JobKind::static_solve;
  job.n_reduced = n_reduced_;
  job.rhs = F;
  job.static_method = static_method_;
  DistributedResult r = run(job);
  if (r.status != 0) throw NumericalError("PETSc backend: " + r.message);
  return std::move(r.solution);
}

}  // namespace tmdfe::solver
