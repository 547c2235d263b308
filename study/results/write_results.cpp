/// \file results.json with the model and the modal, harmonic and static entries and files
/// here; the other analyses' entries come from write_<kind>.cpp.
#include "study/results/write_results.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "common/atomic_output.h"
#include "solver/self_checks.h"
#include "study/results/write_campbell.h"
#include "study/results/write_designed.h"
#include "study/results/result_json.h"
#include "study/results/write_measure.h"
#include "study/results/write_optimise.h"
#include "study/results/write_report.h"
#include "study/results/write_sensitivity.h"
#include "study/results/write_update.h"
#include "study/results/write_vtu.h"

namespace tmdfe::study {

namespace {

using nlohmann::json;

json vec_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

bool is_rigid(const ModalRun& run, Index i) {
  return static_cast<std::size_t>(i) < run.rigid_body.size() &&
         run.rigid_body[static_cast<std::size_t>(i)];
}

json modal_json(const ModalRun& run, const System& s) {
  const solver::ModalResult& r = run.result;
  json modes = json::array();
  for (Index i = 0; i < r.eigenvalues.size(); ++i) {
    json eff = json::object(), gamma = json::object(), frac = json::object();
    for (int d = 0; d < 6; ++d) {
      gamma[direction_name(d)] = run.participation(i, d);
      eff[direction_name(d)] = run.effective_mass(i, d);
      const double ref = s.mass.free_mass(d);
      frac[direction_name(d)] = ref > 0 ? run.effective_mass(i, d) / ref : 0.0;
    }
    modes.push_back({{"index", i + 1},
                     {"frequency_hz", r.frequencies_hz(i)},
                     {"eigenvalue", r.eigenvalues(i)},
                     {"relative_residual", r.relative_residuals(i)},
                     {"rigid_body", is_rigid(run, i)},
                     {"participation_factor", gamma},
                     {"effective_mass", eff},
                     {"effective_mass_fraction", frac}});
  }
  json sums = json::object(), sum_frac = json::object();
  for (int d = 0; d < 6; ++d) {
    const double total = run.effective_mass.rows() ? run.effective_mass.col(d).sum() : 0.0;
    sums[direction_name(d)] = total;
    sum_frac[direction_name(d)] = s.mass.free_mass(d) > 0 ? total / s.mass.free_mass(d) : 0.0;
  }
  return {{"type", "modal"},
          {"n_modes", r.eigenvalues.size()},
          {"modes", modes},
          {"effective_mass_sum", sums},
          {"effective_mass_sum_fraction", sum_frac},
          {"self_checks",
           {{"max_relative_residual",
             r.relative_residuals.size() ? r.relative_residuals.maxCoeff() : 0.0},
            {"residual_tolerance", kResidualTolerance},
            {"max_mass_orthogonality_error", run.orthogonality_error},
            {"orthogonality_tolerance", solver::kOrthogonalityTolerance},
            {"warnings", run.warnings}}},
          {"sturm_check",
           {{"shift", r.sturm_shift},
            {"eigenvalues_below_shift", r.sturm_count},
            {"computed_below_shift", r.sturm_expected},
            {"passed", r.sturm_count == r.sturm_expected}}},
          {"solver",
           {{"method", r.method},
            {"shift", r.shift_used},
            {"iterations", r.n_iterations},
            {"factorizations", r.n_factorizations},
            {"seconds", run.seconds}}}};
}

void write_modes_csv(const std::filesystem::path& path, const ModalRun& run) {
  std::ofstream out(path);
  out.precision(10);
  out << "mode,frequency_hz,eigenvalue,relative_residual";
  for (int d = 0; d < 6; ++d) out << ",effective_mass_" << direction_name(d);
  out << ",rigid_body\n";
  const auto& r = run.result;
  for (Index i = 0; i < r.eigenvalues.size(); ++i) {
    out << i + 1 << ',' << r.frequencies_hz(i) << ',' << r.eigenvalues(i) << ','
        << r.relative_residuals(i);
    for (int d = 0; d < 6; ++d) out << ',' << run.effective_mass(i, d);
    out << ',' << (is_rigid(run, i) ? 1 : 0) << '\n';
  }
  out.close();  // the last buffer is written here: a full disk shows only now
  if (!out) throw std::runtime_error("error writing " + path.string());
}

const char* quantity_name(OutputDef::Quantity q) {
  switch (q) {
    case OutputDef::Quantity::displacement: return "displacement";
    case OutputDef::Quantity::velocity: return "velocity";
    case OutputDef::Quantity::acceleration: return "acceleration";
  }
  return "?";
}

const char* quantity_unit(OutputDef::Quantity q, int direction) {
  const bool rot = direction >= 3;
  switch (q) {
    case OutputDef::Quantity::displacement: return rot ? "rad" : "m";
    case OutputDef::Quantity::velocity: return rot ? "rad/s" : "m/s";
    case OutputDef::Quantity::acceleration: return rot ? "rad/s^2" : "m/s^2";
  }
  return "?";
}

std::string channel_label(const HarmonicChannel& ch) {
  return ch.point + "." + direction_name(ch.direction) + "." + quantity_name(ch.quantity) +
         (ch.relative ? ".relative" : "");
}

json harmonic_checks_json(const HarmonicRun& run) {
  json errors = json::array();
  for (const auto& [f, v] : run.backward_errors) errors.push_back({{"frequency_hz", f}, {"value", v}});
  return {{"backward_errors", errors},
          {"backward_error_tolerance", run.backward_error_tolerance},
          {"warnings", run.warnings}};
}

json harmonic_json(const HarmonicRun& run) {
  json channels = json::array();
  for (const HarmonicChannel& ch : run.channels) {
    std::vector<double> re, im, mag, ph;
    for (const Complex& v : ch.values) {
      re.push_back(v.real());
      im.push_back(v.imag());
      mag.push_back(std::abs(v));
      ph.push_back(std::arg(v) * 180.0 / std::numbers::pi);
    }
    json j = {{"point", ch.point},
              {"direction", direction_name(ch.direction)},
              {"quantity", quantity_name(ch.quantity)},
              {"unit", quantity_unit(ch.quantity, ch.direction)},
              {"motion", ch.relative ? "relative" : "absolute"},
              {"peak", {{"frequency_hz", ch.peak_hz}, {"magnitude", ch.peak}}},
              {"real", re},
              {"imag", im},
              {"magnitude", mag},
              {"phase_deg", ph}};
    if (ch.rms_band >= 0) j["rms_band"] = ch.rms_band;
    channels.push_back(j);
  }
  json ods = json::array();
  for (const OdsShape& o : run.ods) ods.push_back(o.frequency_hz);
  json damped = json::array();
  for (const DampedMode& d : run.damped_modes) {
    damped.push_back({{"frequency_hz", d.frequency_hz},
                      {"damping_ratio", d.damping_ratio},
                      {"whirl", d.whirl > 0 ? "forward" : d.whirl < 0 ? "backward" : "none"}});
  }
  return {{"type", "harmonic"},
          {"method", run.method},
          {"method_reason", run.method_reason},
          {"modes_used", run.modes_used},
          {"static_correction", run.static_correction},
          {"augmentation_vectors", run.augmentation_vectors},
          {"modal_check_error", run.modal_check_error},
          {"self_checks", harmonic_checks_json(run)},
          {"spin_hz", run.spin_hz},
          {"seconds", run.seconds},
          {"frequencies_hz", run.frequencies_hz},
          {"outputs", channels},
          {"ods_hz", ods},
          {"damped_modes", damped}};
}

void write_frf_csv(const std::filesystem::path& path, const HarmonicRun& run) {
  std::ofstream out(path);
  out.precision(10);
  out << "frequency_hz";
  for (const auto& ch : run.channels) {
    const std::string l = channel_label(ch);
    out << ',' << l << ".magnitude," << l << ".phase_deg," << l << ".real," << l << ".imag";
  }
  out << '\n';
  for (std::size_t k = 0; k < run.frequencies_hz.size(); ++k) {
    out << run.frequencies_hz[k];
    for (const auto& ch : run.channels) {
      const Complex v = ch.values[k];
      out << ',' << std::abs(v) << ',' << std::arg(v) * 180.0 / std::numbers::pi << ',' << v.real() << ','
          << v.imag();
    }
    out << '\n';
  }
  out.close();  // the last buffer is written here: a full disk shows only now
  if (!out) throw std::runtime_error("error writing " + path.string());
}

json static_json(const StaticRun& run) {
  json outputs = json::array();
  for (const StaticOutput& o : run.outputs) {
    outputs.push_back({{"point", o.point},
                       {"direction", direction_name(o.direction)},
                       {"unit", o.direction < 3 ? "m" : "rad"},
                       {"value", o.value}});
  }
  json reactions = json::array();
  for (const NodeReaction& r : run.reactions) {
    reactions.push_back({{"node", r.node}, {"kind", r.kind}, {"force", vec_json(r.value.head<3>())},
                         {"moment", vec_json(r.value.tail<3>())}});
  }
  return {{"type", "static"},
          {"max_displacement", {{"value", run.max_displacement},
                                {"node", run.max_displacement_node}}},
          {"outputs", outputs},
          {"applied_resultant", {{"force", vec_json(run.applied.head<3>())},
                                 {"moment_about_origin", vec_json(run.applied.tail<3>())}}},
          {"reaction_resultant", {{"force", vec_json(run.reaction_total.head<3>())},
                                  {"moment_about_origin", vec_json(run.reaction_total.tail<3>())}}},
          {"equilibrium_error", run.equilibrium_error},
          {"reactions", reactions},
          {"seconds", run.seconds}};
}

void write_static_csv(const std::filesystem::path& path, const fem::Model& model,
                      const StaticRun& run) {
  std::ofstream out(path);
  out.precision(10);
  out << "node,x,y,z,ux,uy,uz,rx,ry,rz\n";
  for (Index k = 0; k < model.mesh.n_nodes(); ++k) {
    const Vec3& x = model.mesh.x(k);
    out << model.mesh.node_label(k) << ',' << x(0) << ',' << x(1) << ',' << x(2);
    for (int c = 0; c < 6; ++c) out << ',' << run.u_full(fem::dof_index(k, c));
    out << '\n';
  }
  out.close();  // the last buffer is written here: a full disk shows only now
  if (!out) throw std::runtime_error("error writing " + path.string());
}

json model_json(const Case& c, const BuiltModel& m, const System& s) {
  json j;
  j["tmdfe_version"] = TMDFE_VERSION;
  j["case"] = c.file;
  j["title"] = c.title;
  j["units"] = "SI (m, kg, s, N, rad)";
  j["model"] = {{"nodes", m.model.mesh.n_nodes()},
                {"beam_elements", m.model.beams.size()},
                {"shell_elements", m.model.shells.size()},
                {"springs", m.model.springs.size()},
                {"point_masses", m.model.masses.size()},
                {"rigid_links", m.model.links.size()},
                {"dofs", s.constraints.n_full()},
                {"free_dofs", s.constraints.n_reduced()},
                {"stiffness_nonzeros", s.K.nonZeros()},
                {"total_mass", s.mass.mass},
                {"centre_of_mass", vec_json(s.mass.centre)},
                {"assembly_seconds", s.seconds}};
  return j;
}

/// NumericalError unless every entry of a shape written to a CSV or VTU file is finite
/// (results.json holds only a few of them; check_finite covers it).
void require_finite(bool finite, const std::string& analysis, const std::string& what) {
  if (!finite) {
    throw NumericalError(analysis + ": the " + what +
                         " hold a NaN or an infinity; no result files written");
  }
}

/// The modal, harmonic and static entries and files.
void write_fe_results(const BuiltModel& m, const System& s, const RunResults& r,
                      AtomicOutput& out, json& j, json& list, std::vector<std::string>& names,
                      const mesh::VtuOptions& vtu_options) {
  for (const ModalRun& run : r.modal) {
    require_finite(run.modes_full.allFinite(), run.name, "mode shapes");
    j[run.name] = modal_json(run, s);
    const std::string csv = modes_csv_name(run.name);
    list.push_back({{"name", run.name}, {"type", "modal"}});
    write_modes_csv(out.path(csv), run);
    names.push_back(csv);
    const detail::VtuFiles vtu = detail::write_mode_shape_files(out, m.model, run, vtu_options);
    j[run.name]["files"] = {{"modes_csv", csv},
                            {"mode_shapes_vtu", vtu.vtu},
                            {"mode_shapes_pvd", vtu.pvd}};
    names.push_back(vtu.vtu);
    names.push_back(vtu.pvd);
  }
  for (const HarmonicRun& run : r.harmonic) {
    for (const OdsShape& o : run.ods) {
      require_finite(o.u_full.allFinite(), run.name, "operating deflection shapes");
    }
    j[run.name] = harmonic_json(run);
    const std::string csv = run.name + "_frf.csv";
    write_frf_csv(out.path(csv), run);
    names.push_back(csv);
    j[run.name]["files"] = {{"frf_csv", csv}};
    if (!run.ods.empty()) {
      const detail::VtuFiles vtu = detail::write_ods_files(out, m.model, run, vtu_options);
      names.push_back(vtu.vtu);
      names.push_back(vtu.pvd);
      j[run.name]["files"]["ods_vtu"] = vtu.vtu;
      j[run.name]["files"]["ods_pvd"] = vtu.pvd;
    }
    list.push_back({{"name", run.name}, {"type", "harmonic"}});
  }
  for (const StaticRun& run : r.statics) {
    require_finite(run.u_full.allFinite(), run.name, "displacements");
    j[run.name] = static_json(run);
    const std::string csv = run.name + "_displacements.csv";
    write_static_csv(out.path(csv), m.model, run);
    const std::string vtu = detail::write_static_files(out, m.model, run, vtu_options).vtu;
    names.push_back(csv);
    names.push_back(vtu);
    j[run.name]["files"] = {{"displacements_csv", csv}, {"displacements_vtu", vtu}};
    list.push_back({{"name", run.name}, {"type", "static"}});
  }
}

void write_json(const std::filesystem::path& path, const json& j) {
  std::ofstream f(path);
  f << j.dump(2) << '\n';
  f.close();
  if (!f) throw std::runtime_error("error writing " + path.filename().string());
}

/// The distributed backend's solves for timings.json: per solve its backend, phase times and
/// edge cut, and per rank its rows, nonzeros, elements, factor entries and peak memory.
json backend_json(const std::vector<solver::DistributedResult>& solves) {
  json list = json::array();
  for (const solver::DistributedResult& r : solves) {
    json ranks = json::array();
    for (const solver::RankFigures& f : r.ranks) {
      ranks.push_back({{"rows", f.rows},
                       {"nonzeros", f.nonzeros},
                       {"elements", f.elements},
                       {"factor_entries", f.factor_entries},
                       {"peak_memory_bytes", f.peak_rss}});
    }
    list.push_back({{"kind", r.kind == solver::JobKind::modal ? "modal" : "static"},
                    {"backend", r.backend},
                    {"read_seconds", r.read.wall},
                    {"partition_seconds", r.partition.wall},
                    {"assembly_seconds", r.assembly.wall},
                    {"solve_seconds", r.solve.wall},
                    {"edge_cut", r.edge_cut},
                    {"ranks", ranks}});
  }
  return list;
}

/// Every file into the staging folder of `out`; returns the names written.
std::vector<std::string> write_all(const Case& c, const BuiltModel& m, const System& s,
                                   const RunResults& r, AtomicOutput& out,
                                   const ResultOptions& options) {
  std::vector<std::string> names;
  json j = model_json(c, m, s);
  json list = json::array();
  write_fe_results(m, s, r, out, j, list, names, options.vtu);
  detail::write_measure_results(r, out, j, list, names);
  detail::write_optimise_results(r, j, list);
  for (const std::string& n : detail::write_optimise_files(
           r, [&](const std::string& name) { return out.path(name); }, j))
    names.push_back(n);
  detail::write_designed_snippets(c, r, out, j, names);
  detail::write_update_results(r, out, j, list, names);
  detail::write_sensitivity_results(r.sensitivity, out, j, list, names);
  detail::write_campbell_results(r.campbell, out, j, list, names);
  j["analyses"] = list;
  detail::check_finite(j);
  detail::write_report(c, m, s, r, out, names);
  json timings = detail::split_timings(j);
  if (!r.backend_solves.empty()) timings["backend"] = backend_json(r.backend_solves);
  write_json(out.path("results.json"), j);
  write_json(out.path("timings.json"), timings);
  names.push_back("results.json");
  names.push_back("timings.json");
  return names;
}

/// " (File too large)" for the errno of a failed write, or "" when errno names no write
/// failure (then the message of the writer stands alone).
std::string write_reason(int e) {
  switch (e) {
    case ENOSPC: case EFBIG: case EDQUOT: case EIO: case EACCES: case EPERM: case EROFS:
      return std::string(" (") + std::strerror(e) + ")";
    default:
      return "";
  }
}

}  // namespace

std::string modes_csv_name(const std::string& analysis_name) {
  return analysis_name == "modal" ? "modes.csv" : analysis_name + "_modes.csv";
}

std::vector<std::filesystem::path> write_results(const Case& c, const BuiltModel& m,
                                                 const System& s, const RunResults& r,
                                                 const std::filesystem::path& dir,
                                                 const ResultOptions& options) {
  AtomicOutput out(dir);
  std::vector<std::string> names;
  try {
    errno = 0;
    names = write_all(c, m, s, r, out, options);
  } catch (const InputError&) {
    throw;
  } catch (const NumericalError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // A failed write (full disk, file size limit, ...) or file system operation: the staging
    // folder is removed with `out`, the previous results stay.
    throw OutputError("output folder " + out.dir().string() + ": cannot write the results: " +
                      e.what() + write_reason(errno) +
                      "; nothing written, the previous results, if any, are unchanged");
  }
  out.commit();
  std::vector<std::filesystem::path> paths;
  for (const auto& n : names) paths.push_back(dir / n);
  return paths;
}

}  // namespace tmdfe::study
