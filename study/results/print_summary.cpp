/// \file `tmdfe` summaries on stdout: the model and the modal, harmonic and static tables here
/// (write_results.cpp writes their files); the other analyses' tables stand in print_<kind>.cpp
/// next to write_<kind>.cpp.
#include "study/results/print_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "study/build/validate.h"
#include "study/results/print_campbell.h"
#include "study/results/print_measure.h"
#include "study/results/print_optimise.h"
#include "study/results/print_sensitivity.h"
#include "study/results/print_update.h"

namespace tmdfe::study {

namespace {

void print_title(const Case& c) {
  std::printf("%s\n", c.title.empty() ? c.file.c_str() : c.title.c_str());
}

void print_model(const BuiltModel& m, const System& s) {
  std::printf(
      "  model: %d nodes, %zu beam elements, %zu shell elements, %zu springs, %zu masses, "
      "%zu rigid links\n",
      m.model.mesh.n_nodes(), m.model.beams.size(), m.model.shells.size(), m.model.springs.size(),
      m.model.masses.size(), m.model.links.size());
  std::printf("  %d free DOF of %d; total mass %.6g kg at (%.4g, %.4g, %.4g) m\n",
              s.constraints.n_reduced(), s.constraints.n_full(), s.mass.mass, s.mass.centre.x(),
              s.mass.centre.y(), s.mass.centre.z());
}

void print_modal(const ModalRun& run, const System& s) {
  std::printf("  %s: %d modes (Sturm check %d = %d)\n", run.name.c_str(),
              static_cast<int>(run.result.eigenvalues.size()), run.result.sturm_count,
              run.result.sturm_expected);
  std::printf("    mode  frequency_hz   eff.mass x/y/z fraction      residual\n");
  for (Index i = 0; i < run.result.eigenvalues.size(); ++i) {
    auto frac = [&](int d) {
      return s.mass.free_mass(d) > 0 ? run.effective_mass(i, d) / s.mass.free_mass(d) : 0.0;
    };
    const bool rigid = static_cast<std::size_t>(i) < run.rigid_body.size() &&
                       run.rigid_body[static_cast<std::size_t>(i)];
    std::printf("    %4d  %12.5f   %5.3f %5.3f %5.3f   %9.2e%s\n", static_cast<int>(i + 1),
                run.result.frequencies_hz(i), frac(0), frac(1), frac(2),
                run.result.relative_residuals(i), rigid ? "   rigid-body mode" : "");
  }
  for (const std::string& w : run.warnings) std::printf("    warning: %s\n", w.c_str());
}

void print_harmonic(const HarmonicRun& h) {
  std::printf("  %s: %zu frequencies, %s method (%s)\n", h.name.c_str(), h.frequencies_hz.size(),
              h.method.c_str(), h.method_reason.c_str());
  // |value| at the case's `include` frequencies (e.g. the running speed), up to three
  std::vector<std::size_t> at;
  for (double f : h.include_hz) {
    const auto it = std::find(h.frequencies_hz.begin(), h.frequencies_hz.end(), f);
    if (it != h.frequencies_hz.end() && at.size() < 3) {
      at.push_back(static_cast<std::size_t>(it - h.frequencies_hz.begin()));
    }
  }
  std::printf("    output                          peak        at Hz      band RMS");
  for (std::size_t k : at) std::printf("   at %6.2f Hz", h.frequencies_hz[k]);
  std::printf("\n");
  for (const auto& ch : h.channels) {
    static const char* kQuantity[] = {"disp", "vel", "acc"};
    const std::string label = ch.point + " " + direction_name(ch.direction) + " " +
                              kQuantity[static_cast<int>(ch.quantity)];
    std::printf("    %-28s %11.4e  %9.3f  ", label.c_str(), ch.peak, ch.peak_hz);
    if (ch.rms_band >= 0) {
      std::printf("%11.4e", ch.rms_band);
    } else {
      std::printf("%11s", "");
    }
    for (std::size_t k : at) std::printf("   %12.4e", std::abs(ch.values[k]));
    std::printf("\n");
  }
  for (const std::string& w : h.warnings) std::printf("    warning: %s\n", w.c_str());
}

void print_static(const StaticRun& st) {
  std::printf("  %s: static, max |u| = %.4e m at %s, equilibrium error %.1e\n", st.name.c_str(),
              st.max_displacement, st.max_displacement_node.c_str(), st.equilibrium_error);
  for (const auto& o : st.outputs) {
    std::printf("    %-28s %12.4e %s\n", (o.point + " " + direction_name(o.direction)).c_str(),
                o.value, o.direction < 3 ? "m" : "rad");
  }
  std::printf("    reaction resultant F = (%.4g, %.4g, %.4g) N\n", st.reaction_total(0),
              st.reaction_total(1), st.reaction_total(2));
}

/// Each distributed solve's figures (tmdfe run --backend petsc): ranks, rows and peak memory
/// per rank, phase times.
void print_backend(const std::vector<solver::DistributedResult>& solves) {
  int i = 0;
  for (const solver::DistributedResult& r : solves) {
    std::printf("  backend solve %d (%s): %s; partition %.2f s, assembly %.2f s, solve %.2f s "
                "(rank 0, wall); %lld node-graph edges cut\n",
                ++i, r.kind == solver::JobKind::modal ? "modal" : "static", r.backend.c_str(), r.partition.wall, r.assembly.wall, r.solve.wall,
                static_cast<long long>(r.edge_cut));
    for (std::size_t k = 0; k < r.ranks.size(); ++k) {
      const solver::RankFigures& f = r.ranks[k];
      std::printf("    rank %zu: %lld rows, %lld nonzeros of K, %lld elements, factor %.3g "
                  "entries, peak memory %s\n",
                  k, static_cast<long long>(f.rows), static_cast<long long>(f.nonzeros),
                  static_cast<long long>(f.elements), f.factor_entries,
                  format_bytes(f.peak_rss).c_str());
    }
  }
}

}  // namespace

void print_summary(const Case& c, const BuiltModel& m, const System& s, const RunResults& r) {
  print_title(c);
  print_model(m, s);
  for (const auto& run : r.modal) print_modal(run, s);
  for (const auto& h : r.harmonic) print_harmonic(h);
  for (const auto& st : r.statics) print_static(st);
  for (const auto& sim : r.simulations) detail::print_simulate(sim);
  for (const auto& id : r.identifications) detail::print_identify(id);
  for (const auto& ev : r.evaluations) detail::print_evaluate(ev);
  detail::print_bars(r.bars);
  for (const auto& o : r.optimise) detail::print_optimise(o);
  for (const auto& u : r.updates) detail::print_update(u);
  for (const auto& sr : r.sensitivity) detail::print_sensitivity(sr);
  for (const auto& cr : r.campbell) detail::print_campbell(cr);
  print_backend(r.backend_solves);
}

void print_files_written(double seconds, const std::string& dir,
                         const std::vector<std::filesystem::path>& files) {
  std::printf("  results (%.2f s) in %s/: ", seconds, dir.c_str());
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::printf("%s%s", i ? ", " : "", files[i].filename().c_str());
  }
  std::printf("\n");
}

void print_simulate_summary(const Case& c, const std::vector<SimulateRun>& runs,
                            const std::vector<std::filesystem::path>& files) {
  print_title(c);
  for (const auto& sim : runs) detail::print_simulate(sim);
  for (const auto& f : files) std::printf("  record: %s\n", f.c_str());
}

void print_check_summary(const std::string& case_path, const Case& c, const BuiltModel& m,
                         const System& s) {
  std::printf("%s: ok (%d nodes, %d free DOF, %zu analyses)\n", case_path.c_str(),
              m.model.mesh.n_nodes(), s.constraints.n_reduced(), c.analyses.size());
}

}  // namespace tmdfe::study
