// Absorber design benchmark (not a test): the study's case — the 65 kg pump (6-DOF rigid
// body on four rubber mounts, cases/pump_on_mounts.yaml) with three 1-DOF absorbers of
// 0.65 kg at its CG along x, y, z (k and c designed: 6 variables) under the unbalance tones
// 3.0 / 1.8 (90°) / 2.0 N, minimising the RMS displacement over 25–55 Hz — by Ipopt (exact
// adjoint gradients, L-BFGS) and by Nelder–Mead (NLopt, the study's fminsearch) side by side:
// iterations, objective and gradient evaluations, wall time, final objective and design.
// Usage: absorber_bench [grid points (default 121)]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "absorber/classical_tuning.h"
#include "absorber/lumped_absorber.h"
#include "absorber/objective.h"
#include "optimise/ipopt_adapter.h"
#include "optimise/nelder_mead.h"

using namespace tmdfe;
using namespace tmdfe::absorber;
using namespace tmdfe::optimise;

namespace {

/// u_p = u + θ × r: the 3 × 6 map from rigid-body DOFs to the point r.
Eigen::Matrix<double, 3, 6> point_map(const Vec3& r) {
  Eigen::Matrix<double, 3, 6> t = Eigen::Matrix<double, 3, 6>::Zero();
  t.leftCols(3).setIdentity();
  t(0, 4) = r.z();
  t(0, 5) = -r.y();
  t(1, 3) = -r.z();
  t(1, 5) = r.x();
  t(2, 3) = r.y();
  t(2, 4) = -r.x();
  return t;
}

solver::DynamicSystem pump_on_mounts() {
  Mat6 K = Mat6::Zero(), C = Mat6::Zero(), M = Mat6::Zero();
  const Vec3 k(1.0e5, 2.375e5, 2.375e5), c(89, 181.25, 169.25);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const auto t = point_map(Vec3(0.15 * sx, 0.15 * sy, 0.0));
      K += t.transpose() * k.asDiagonal() * t;
      C += t.transpose() * c.asDiagonal() * t;
    }
  }
  M.diagonal() << 65, 65, 65, 2.32, 2.32, 0.73;
  solver::DynamicSystem s;
  s.K = K.sparseView();
  s.C = C.sparseView();
  s.M = M.sparseView();
  return s;
}

void print(const char* method, const DesignResult& r, const DesignProblem& p) {
  std::printf("%-12s %-10s %6d %8d %8d %10.3f  %.9e\n", method, to_string(r.status), r.iterations,
              r.n_objective_evaluations, r.n_gradient_evaluations, r.wall_seconds, r.objective);
  if (!r.ok()) {
    std::printf("  %s\n", r.message.c_str());
    return;
  }
  for (Index i = 0; i < p.n_parameters(); ++i) {
    const double v = r.design[i];
    std::printf("  %-10s %12.6g %s", p.variable_names()[static_cast<size_t>(i)].c_str(), v,
                p.model().parameters()[static_cast<size_t>(i)].unit.c_str());
    if (i % 2 == 0) std::printf("   (f_a = %.3f Hz)", std::sqrt(v / 0.65) / (2 * std::numbers::pi));
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 121;
  const double m = 0.65, w = 2 * std::numbers::pi * 47.0;
  std::vector<LumpedAbsorber> abs;
  const char* label[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    // Start: tuned to the 47 Hz tone, ζ_a = 5 %.
    const AbsorberTuning t = tuning(m, w, 1.0, 0.05);
    Vector a = Vector::Zero(6);
    a[d] = 1.0;
    LumpedAbsorber ab = single_absorber(std::string("tmd_") + label[d], label[d], a, m, t.k, t.c);
    ab.directions[0].k_choice = {true, 0.2 * t.k, 5 * t.k, t.k};
    ab.directions[0].c_choice = {true, 0.01 * t.c, 50 * t.c, t.c};
    abs.push_back(ab);
  }
  const LumpedAbsorberDesign design(pump_on_mounts(), abs);
  ComplexVector f = ComplexVector::Zero(design.n_dofs());
  f[0] = 3.0;
  f[1] = Complex(0, 1.8);
  f[2] = 2.0;
  std::vector<double> hz;
  for (int i = 0; i < n; ++i) hz.push_back(25.0 + 30.0 * i / (n - 1));
  Objective obj;
  for (int d = 0; d < 3; ++d) {
    Vector e = Vector::Zero(6);
    e[d] = 1.0;
    obj.response.outputs.push_back({label[d], design.base_output(e)});
  }
  obj.response.points = band_points(hz, f);

  std::printf("study rig: %d DOF, %d design variables, %d frequencies in 25–55 Hz\n",
              design.n_dofs(), design.n_parameters(), n);
  DesignProblem p_ip(design, obj, {}, design.initial_design());
  std::printf("start RMS %.6e m\n\n", p_ip.objective_at(design.initial_design()));
  std::printf("%-12s %-10s %6s %8s %8s %10s  %s\n", "method", "status", "iter", "f evals",
              "g evals", "wall s", "RMS (m)");
  IpoptOptions io;
  if (std::getenv("TMDFE_IPOPT_PRINT"))
    io.print_level = std::atoi(std::getenv("TMDFE_IPOPT_PRINT"));
  const DesignResult ip = solve_ipopt(p_ip, io);
  print("Ipopt", ip, p_ip);
  DesignProblem p_nm(design, obj, {}, design.initial_design());
  const DesignResult nm = solve_nelder_mead(p_nm);
  print("Nelder-Mead", nm, p_nm);
  if (ip.ok() && nm.ok()) {
    std::printf("\nrelative objective difference %.2e; wall-time ratio NM/Ipopt %.1f\n",
                std::abs(ip.objective - nm.objective) / ip.objective,
                nm.wall_seconds / ip.wall_seconds);
  }
  return ip.ok() && nm.ok() ? 0 : 2;
}
