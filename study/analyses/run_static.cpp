#include "study/analyses/run_static.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "fem/spring_element.h"
#include "solver/cholmod_solver.h"

namespace tmdfe::study {

namespace {

/// Resultant (force, moment about the origin) of a full-size load vector.
Vec6 resultant(const fem::Model& model, const Vector& f) {
  const Matrix R = fem::rigid_body_modes(model.mesh, Vec3::Zero());
  return R.transpose() * f;  // virtual work of f on unit rigid motions
}

/// Reactions on the structure: of the mounts to ground (−K_g u at their node), then of the
/// supported nodes; with their resultant about the origin in run.reaction_total.
void add_reactions(const fem::Model& model, const System& s, const Vector& f, StaticRun& run) {
  std::vector<NodeReaction> mount_reactions;
  Vector r_mounts = Vector::Zero(model.n_dofs());
  for (const fem::Spring& sp : model.springs) {
    if (sp.n2 >= 0) continue;
    Mat6 kg;
    fem::ground_spring_matrix(model.mesh.x(sp.n1), sp.location, sp.frame, sp.k, kg);
    NodeReaction nr;
    nr.node = model.mesh.node_label(sp.n1);
    nr.kind = "mount";
    nr.value = -kg * run.u_full.segment<6>(fem::dof_index(sp.n1, 0));
    mount_reactions.push_back(nr);
    r_mounts.segment<6>(fem::dof_index(sp.n1, 0)) += nr.value;
  }
  // Reactions at the supported DOFs: K_s u = f + r with K_s = K − K_g the stiffness without
  // the mounts to ground, so r = K u − f + r_mounts there.
  const Vector r_full = s.full.K * run.u_full - f + r_mounts;
  std::vector<char> fixed(model.n_dofs(), 0);
  for (const fem::FixedDof& fd : model.fixed) fixed[fem::dof_index(fd.node, fd.component)] = 1;
  Vector r_only = Vector::Zero(model.n_dofs());
  std::vector<Index> support_nodes;
  for (const fem::FixedDof& fd : model.fixed) {
    if (support_nodes.empty() || support_nodes.back() != fd.node) support_nodes.push_back(fd.node);
  }
  std::sort(support_nodes.begin(), support_nodes.end());
  support_nodes.erase(std::unique(support_nodes.begin(), support_nodes.end()), support_nodes.end());
  for (Index node : support_nodes) {
    NodeReaction nr;
    nr.node = model.mesh.node_label(node);
    nr.kind = "support";
    for (int k = 0; k < 6; ++k) {
      const Index g = fem::dof_index(node, k);
      if (fixed[g]) nr.value(k) = r_only(g) = r_full(g);
    }
    run.reactions.push_back(nr);
  }
  r_only += r_mounts;
  run.reactions.insert(run.reactions.end(), mount_reactions.begin(), mount_reactions.end());
  run.reaction_total = resultant(model, r_only);
}

/// |applied + reactions| / |applied|, forces and moments, the moments over the model's size.
double equilibrium_error(const fem::Model& model, const Vec6& applied, const Vec6& reactions) {
  Vec3 lo = model.mesh.x(0), hi = lo;
  for (const Vec3& x : model.mesh.coordinates()) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double size = std::max((hi - lo).norm(), 1e-300);
  const double scale = applied.head<3>().norm() + applied.tail<3>().norm() / size;
  const Vec6 sum = applied + reactions;
  return scale > 0 ? (sum.head<3>().norm() + sum.tail<3>().norm() / size) / scale : 0.0;
}

}  // namespace

StaticRun run_static(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                     const Log& log, solver::DistributedSolver* backend) {
  const auto t0 = std::chrono::steady_clock::now();
  const StaticAnalysisDef& d = a.as<StaticAnalysisDef>();
  StaticRun run;
  run.name = a.name;
  const fem::Model& model = m.model;

  Vector f = Vector::Zero(model.n_dofs());
  if (!d.loads.empty()) f = resolve_loads(c, d.loads, m).at(0.0).real();
  if (d.gravity) {
    // Self-weight: the inertia force of a uniform acceleration g of every mass, f = M r_g.
    const Matrix R = fem::rigid_body_modes(model.mesh, Vec3::Zero());
    f += s.full.M * (R.leftCols(3) * *d.gravity);
  }
  run.applied = resultant(model, f);

  Vector u_r;
  if (backend) {
    try {
      u_r = backend->solve_static(s.constraints.reduce_rhs(f)).col(0);
    } catch (const NumericalError& e) {
      throw NumericalError(a.name + ": " + e.what());
    }
  } else {
    solver::CholmodSolver chol(solver::FactorKind::supernodal_llt);
    chol.analyze_pattern(s.K);
    if (chol.factorize(s.K) != solver::FactorStatus::success) {
      throw NumericalError(a.name + ": K could not be factorised (not positive definite: a "
                                    "mechanism, or out of memory)");
    }
    u_r = chol.solve(s.constraints.reduce_rhs(f));
  }
  run.u_full = s.constraints.expand(u_r);
  if (!run.u_full.allFinite()) throw NumericalError(a.name + ": the solution is not finite");

  add_reactions(model, s, f, run);
  run.equilibrium_error = equilibrium_error(model, run.applied, run.reaction_total);
  for (Index node = 0; node < model.mesh.n_nodes(); ++node) {
    const double t = run.u_full.segment<3>(fem::dof_index(node, 0)).norm();
    if (t > run.max_displacement) {
      run.max_displacement = t;
      run.max_displacement_node = model.mesh.node_label(node);
    }
  }
  for (const OutputDef& o : d.outputs) {
    const Index node = resolve_node(m, o.at);
    for (int dir : o.directions) {
      run.outputs.push_back({o.at.name, dir, run.u_full(fem::dof_index(node, dir))});
    }
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": static solve in " << run.seconds << " s, max |u| = "
        << run.max_displacement << " m at " << run.max_displacement_node
        << ", equilibrium error " << run.equilibrium_error;
    log(msg.str());
  }
  return run;
}

}  // namespace tmdfe::study
