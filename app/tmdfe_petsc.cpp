// tmdfe-petsc: the ranks of the PETSc backend (tmdfe run --backend petsc starts them as
// `mpirun -np N tmdfe-petsc MODEL JOB RESULT`). Rank 0 reads the model and the job and
// broadcasts them; every rank partitions the node graph (PETSc's partitioner), assembles its
// own elements into the reduced numbering of the whole model's constraints (the serial
// elimination, fem::assemble_reduced), and takes part in the solve; rank 0 writes the result
// with every rank's figures. Exit 0 when a result was written (it may report a numerical
// failure), 2 when a rank failed.
#include <sys/resource.h>

#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/model_io.h"
#include "fem/partition.h"
#include "solver/distributed_job.h"
#include "solver/petsc/petsc_backend.h"

namespace {

using namespace tmdfe;
namespace petsc = solver::petsc;

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);
}

struct Args {
  std::string model, job, result;
  bool verbose = false;
};

/// This process's resident and peak resident memory now (VmRSS, VmHWM of /proc/self/status).
std::string memory_now() {
  std::ifstream f("/proc/self/status");
  std::string line, rss = "?", hwm = "?";
  const auto kb = [](const std::string& l) {
    return std::to_string(std::stol(l.substr(6)) / 1024);
  };
  while (std::getline(f, line)) {
    if (line.rfind("VmRSS:", 0) == 0) rss = kb(line);
    if (line.rfind("VmHWM:", 0) == 0) hwm = kb(line);
  }
  return "rank 0 resident " + rss + " MiB, peak " + hwm + " MiB";
}

/// A progress line on rank 0 (--verbose) with rank 0's memory, to see which phase binds.
void say(const petsc::Session& s, bool verbose, const std::string& what) {
  if (verbose && s.rank() == 0) {
    std::cerr << "tmdfe-petsc: " << what << " (" << memory_now() << ")" << std::endl;
  }
}

/// The PETSc numbering of the reduced DOFs: each follows its node's rank, and PETSc's rows are
/// the DOFs of rank 0's nodes, then rank 1's, each in the reduced order.
struct Numbering {
  std::vector<Index> petsc_row;  ///< of each reduced DOF
  Index n_local = 0;             ///< rows of this rank
};

Numbering number_dofs(const fem::Constraints& con, const std::vector<int>& node_rank, int size,
                      int rank) {
  const Index n = con.n_reduced();
  std::vector<Index> per_rank(static_cast<std::size_t>(size) + 1, 0);
  std::vector<int> dof_rank(static_cast<std::size_t>(n));
  for (Index r = 0; r < n; ++r) {
    const int owner = node_rank[static_cast<std::size_t>(con.full_dof(r) / fem::kDofsPerNode)];
    dof_rank[static_cast<std::size_t>(r)] = owner;
    ++per_rank[static_cast<std::size_t>(owner) + 1];
  }
  for (std::size_t p = 1; p < per_rank.size(); ++p) per_rank[p] += per_rank[p - 1];
  Numbering out;
  out.petsc_row.resize(static_cast<std::size_t>(n));
  std::vector<Index> next(per_rank.begin(), per_rank.end() - 1);
  for (Index r = 0; r < n; ++r) {
    out.petsc_row[static_cast<std::size_t>(r)] =
        next[static_cast<std::size_t>(dof_rank[static_cast<std::size_t>(r)])]++;
  }
  out.n_local = per_rank[static_cast<std::size_t>(rank) + 1] - per_rank[static_cast<std::size_t>(rank)];
  return out;
}

/// Node-graph edges whose ends lie on different ranks.
Index edge_cut(const fem::NodeGraph& graph, const std::vector<int>& node_rank) {
  Index cut = 0;
  for (std::size_t i = 0; i + 1 < graph.offsets.size(); ++i) {
    for (Index k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(graph.adjacency[static_cast<std::size_t>(k)]);
      if (j > i && node_rank[i] != node_rank[j]) ++cut;
    }
  }
  return cut;
}

/// Every rank's figures, on rank 0.
std::vector<solver::RankFigures> gather_figures(const solver::RankFigures& mine) {
  const std::string bytes(reinterpret_cast<const char*>(&mine), sizeof mine);
  std::vector<solver::RankFigures> out;
  for (const std::string& b : petsc::gather(bytes)) {
    solver::RankFigures f;
    std::memcpy(&f, b.data(), sizeof f);
    out.push_back(f);
  }
  return out;
}

/// The job's solve on the distributed problem, into `out`. A failed static solve is a status
/// of the result (the driver reports it), not an abort.
void solve(const solver::DistributedJob& job, const fem::Model& model, const fem::Constraints& con,
           petsc::Problem& problem, solver::DistributedResult& out) {
  if (job.kind == solver::JobKind::modal) {
    out.modal = problem.solve_modes(job.modal);
    return;
  }
  const Matrix near_null = job.static_method == solver::StaticMethod::cg_gamg
                               ? con.restrict(fem::rigid_body_modes(model.mesh, Vec3::Zero()))
                               : Matrix();
  try {
    out.solution = problem.solve_static(job.rhs, job.static_method, job.cg_tolerance, near_null,
                                        out.iterations);
  } catch (const std::runtime_error& e) {
    out.status = 1;
    out.message = e.what();
  }
}

/// The solve of one job on every rank; the result on rank 0.
solver::DistributedResult work(const petsc::Session& session, const Args& a) {
  solver::DistributedResult out;
  solver::Stopwatch read_watch;
  std::string model_bytes, job_bytes;
  if (session.rank() == 0) {
    model_bytes = solver::read_exchange_file(a.model);
    job_bytes = solver::read_exchange_file(a.job);
  }
  petsc::broadcast(model_bytes);
  petsc::broadcast(job_bytes);
  const fem::Model model = fem::deserialize_model(model_bytes);
  model_bytes.clear();
  model_bytes.shrink_to_fit();
  const solver::DistributedJob job = solver::decode_job(job_bytes);
  const fem::Constraints con(model);
  if (con.n_reduced() != job.n_reduced) {
    throw std::runtime_error("the model has " + std::to_string(con.n_reduced()) +
                             " reduced DOF here but " + std::to_string(job.n_reduced) +
                             " in the driver");
  }
  read_watch.add_to(out.read);
  say(session, a.verbose, "model read: " + std::to_string(con.n_reduced()) + " DOF");

  solver::Stopwatch part_watch;
  const fem::NodeGraph graph = fem::node_graph(model);
  const std::vector<int> node_rank = petsc::partition_graph(graph.offsets, graph.adjacency);
  out.edge_cut = edge_cut(graph, node_rank);
  Numbering num = number_dofs(con, node_rank, session.size(), session.rank());
  const fem::Model part = fem::model_part(model, node_rank, session.rank());
  part_watch.add_to(out.partition);
  say(session, a.verbose, "partitioned");

  solver::Stopwatch asm_watch;
  fem::AssemblyOptions ao;
  ao.which = fem::MatrixSet::stiffness_and_mass();
  ao.threads = 1;  // one process per core
  fem::GlobalMatrices A = fem::assemble_reduced(part, con, ao);
  say(session, a.verbose, "this rank's K and M assembled");
  petsc::Problem problem(A.K, A.M, std::move(num.petsc_row), num.n_local);
  A = {};
  asm_watch.add_to(out.assembly);
  say(session, a.verbose, "PETSc K and M on " + std::to_string(session.size()) + " ranks");

  solver::Stopwatch solve_watch;
  out.kind = job.kind;
  solve(job, model, con, problem, out);
  solve_watch.add_to(out.solve);
  say(session, a.verbose, "solved");

  solver::RankFigures mine;
  mine.rows = num.n_local;
  mine.nonzeros = problem.local_nonzeros();
  mine.elements = static_cast<Index>(part.beams.size() + part.shells.size() +
                                     part.springs.size() + part.masses.size());
  mine.peak_rss = peak_rss_bytes();
  mine.factor_entries = problem.factor_entries();
  out.ranks = gather_figures(mine);
  out.backend = petsc::Session::versions() + " on " + std::to_string(session.size()) +
                " MPI rank" + (session.size() == 1 ? "" : "s");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  int k = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--verbose") {
      a.verbose = true;
    } else if (k == 0) {
      a.model = s, ++k;
    } else if (k == 1) {
      a.job = s, ++k;
    } else if (k == 2) {
      a.result = s, ++k;
    }
  }
  if (k != 3) {
    std::cerr << "usage: mpirun -np N tmdfe-petsc MODEL JOB RESULT [--verbose]\n"
                 "(started by tmdfe run CASE --backend petsc --ranks N)"
              << std::endl;
    return 1;
  }
  int code = 0;
  {
    petsc::Session session;
    std::string failure;
    solver::DistributedResult r;
    try {
      r = work(session, a);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    if (!failure.empty()) {
      // The other ranks may be waiting in a collective call: end them all.
      std::cerr << "tmdfe-petsc rank " << session.rank() << ": " << failure << std::endl;
      petsc::abort_all(2);
    }
    if (session.rank() == 0) {
      try {
        solver::write_exchange_file(a.result, solver::encode_result(r));
      } catch (const std::exception& e) {
        std::cerr << "tmdfe-petsc: " << e.what() << std::endl;
        code = 2;
      }
    }
  }
  return code;
}
