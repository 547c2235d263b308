/// \file The shared validation pass (validate.h). The size estimates are deliberately low
/// (a fill of 5 for the factor of K, no temporaries): they refuse only what cannot fit.
#include "study/build/validate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>

#include "study/build/parameters.h"

namespace tmdfe::study {

namespace {

constexpr double kBytesPerDof = 1000;     ///< assembled K, M, C and the DOF map, per DOF
constexpr double kBytesPerElement = 200;  ///< element records and connectivity
constexpr double kFactorFill = 5;         ///< nonzeros of a factor of K per nonzero of K
constexpr double kDouble = 8, kComplex = 16;

/// Physical memory, or the cgroup v2 limit when it is lower.
double machine_memory() {
  const double pages = static_cast<double>(::sysconf(_SC_PHYS_PAGES));
  const double page = static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  double bytes = pages > 0 && page > 0 ? pages * page : 8e9;
  std::ifstream cg("/sys/fs/cgroup/memory.max");
  double limit = 0;
  if (cg >> limit && limit > 0) bytes = std::min(bytes, limit);
  return bytes;
}

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

struct Contribution {
  double elements = 0;
  SourceLocation where;
  std::string key;
};

/// Members' and platforms' elements and nodes; the largest single contributor in `top`.
void count_case(const Case& c, double& elements, double& nodes, Contribution& top) {
  const auto add = [&](double e, double n, const SourceLocation& where, const std::string& key) {
    elements += e;
    nodes += n;
    if (e > top.elements) top = {e, where, key};
  };
  for (std::size_t i = 0; i < c.members.size(); ++i) {
    const MemberDef& d = c.members[i];
    add(d.elements, d.elements + 1.0, d.where, "members[" + std::to_string(i) + "].elements");
  }
  for (const auto& [name, d] : c.platforms) {
    const mesh::PlatformParams& p = d.params;
    const double nx = p.element_size > 0 ? std::ceil(p.length / p.element_size) : p.nx;
    const double ny = p.element_size > 0 ? std::ceil(p.width / p.element_size) : p.ny;
    const double o = p.quadratic ? 2 : 1;  // 9-node quads: mid-side and centre nodes too
    add(nx * ny * (p.triangles ? 2 : 1), (o * nx + 1) * (o * ny + 1), d.where,
        "platforms." + name);
  }
  for (const AbsorberDef& a : c.absorbers) {
    add(a.kind == AbsorberDef::Kind::bar ? a.elements + 1 : 2, a.elements + 2.0, a.where,
        "absorbers." + a.name);
  }
  nodes += static_cast<double>(c.nodes.size() + c.bodies.size());
}

[[noreturn]] void refuse(const SizeEstimate& e, const Limits& limits, const SourceLocation& where,
                         const std::string& key) {
  throw input_error(where, key,
                    e.basis + ": an estimated " + format_bytes(e.bytes) + " of memory for " +
                        e.what + "; expected at most the memory limit, " + limits.describe());
}

/// The harmonic grid's points (the resonance clusters counted for 10 modes when the modes
/// are not known yet) and the memory of its outputs, ODS and factor.
SizeEstimate harmonic_estimate(const AnalysisDef& a, const HarmonicAnalysisDef& h, double n,
                               double nnz, double n_full) {
  const double modes = h.modes > 0 ? h.modes : 10;
  const double points =
      h.points + h.resonance_points * modes + static_cast<double>(h.extra_hz.size());
  double channels = 0;
  for (const OutputDef& o : h.outputs) channels += static_cast<double>(o.directions.size());
  const double bytes = points * (4 * kDouble + channels * 5 * kComplex) +
                       kComplex * kFactorFill * nnz + modes * n * kDouble +
                       static_cast<double>(h.ods_hz.size()) * n_full * kComplex;
  return {"analysis " + a.name, bytes,
          g(points) + " frequency points x " + g(n) + " DOF (" + g(channels) + " output channels)"};
}

/// The lowest `nev` modes of n DOF: the dense path (n ≤ 1000) holds a few n × n matrices,
/// Lanczos a basis of about 2 nev + 1 vectors and its Ritz matrix.
double modes_bytes(double nev, double n, double nnz) {
  const double factor = kDouble * kFactorFill * nnz;
  if (n <= 1000) return 3 * n * n * kDouble + factor;
  const double ncv = std::min(n, std::max(2 * nev + 1, 20.0));
  return 2 * ncv * n * kDouble + 2 * ncv * ncv * kDouble + factor;
}

/// The memory estimate of one analysis (0 bytes for kinds without a size of their own).
SizeEstimate analysis_estimate(const Case& c, const AnalysisDef& a, const System& s) {
  const double n = s.K.rows(), nnz = static_cast<double>(s.K.nonZeros());
  const double n_full = s.constraints.n_full();
  const std::string what = "analysis " + a.name;
  if (const auto* d = a.get_if<ModalAnalysisDef>(); d && !d->band_hz) {
    return {what, modes_bytes(d->modes, n, nnz), g(d->modes) + " modes x " + g(n) + " DOF"};
  }
  if (const auto* d = a.get_if<HarmonicAnalysisDef>())
    return harmonic_estimate(a, *d, n, nnz, n_full);
  if (const auto* d = a.get_if<SensitivityAnalysisDef>()) {
    return {what, modes_bytes(d->modes, n, nnz) + d->modes * n * kDouble * d->parameters.size(),
            g(d->modes) + " modes x " + g(n) + " DOF x " + g(d->parameters.size()) + " parameters"};
  }
  if (const auto* d = a.get_if<UpdateAnalysisDef>()) {
    return {what, 2 * modes_bytes(d->modes, n, nnz), g(d->modes) + " modes x " + g(n) + " DOF"};
  }
  if (const auto* d = a.get_if<SimulateAnalysisDef>()) {
    const auto it = c.measurements.find(d->measurement);
    if (it != c.measurements.end()) {
      const double samples = d->duration * it->second.sample_rate;
      const double channels = static_cast<double>(it->second.channels.size()) + 3;
      return {what, samples * channels * 4 * kDouble,
              g(samples) + " samples x " + g(channels) + " channels"};
    }
  }
  return {what, 0, ""};
}

/// `modes` of an analysis at most the free DOF (more modes than DOF do not exist).
void check_mode_count(const AnalysisDef& a, std::size_t i, int modes, Index n_free) {
  if (modes > n_free) {
    throw input_error(a.where, "analyses[" + std::to_string(i) + "].modes",
                      std::to_string(modes) + "; expected at most the model's " +
                          std::to_string(n_free) +
                          " free DOF (a model has as many modes as "
                          "free DOF)");
  }
}

void check_outputs(const BuiltModel& m, const std::vector<OutputDef>& outputs) {
  for (const OutputDef& o : outputs) resolve_node(m, o.at);
}

/// The load of a base motion of some supports (direct partitioning) holds the coupling of
/// the moving supports to the free DOFs: a designed absorber attached at a moving support
/// would make it change with the design.
void check_designed_on_moving_supports(const Case& c, const AnalysisDef& a, std::size_t i,
                                       const OptimiseAnalysisDef& d, const BuiltModel& m,
                                       const std::set<std::string>& designed) {
  std::set<Index> moving;
  for (const std::string& set : d.loads) {
    for (const LoadDef& l : c.loads.at(set)) {
      if (l.kind != LoadDef::Kind::base_motion || l.supports.empty()) continue;
      std::set<Index> named;
      for (const PointRef& ref : l.supports) {
        const auto* nodes = m.model.mesh.find_set(ref.name);
        if (nodes) named.insert(nodes->begin(), nodes->end());
        else named.insert(resolve_node(m, ref));
      }
      for (const fem::FixedDof& f : m.model.fixed)
        if (named.count(f.node)) moving.insert(f.node);
    }
  }
  for (const BuiltAbsorber& b : m.absorbers) {
    if (!designed.count("absorbers." + b.name) || !moving.count(b.attachment)) continue;
    throw input_error(b.def->where, "absorbers." + b.name,
                      "attached at a moving support, under the base motion of analyses[" +
                          std::to_string(i) + "] (" + a.name +
                          "), which designs it; expected a designed absorber away from the "
                          "moving supports (their coupling would change with the design)");
  }
}

/// An optimise analysis poses its design on the structure without the absorbers it designs
/// (study/analyses/optimise/optimise_setup.cpp), so its loads and outputs must act on points
/// that exist there: not on a designed absorber's own nodes ("tmd", "bar.tip").
void check_design_points(const Case& c, const AnalysisDef& a, std::size_t i,
                         const OptimiseAnalysisDef& d, const BuiltModel& m) {
  std::set<std::string> designed;
  for (const DesignVariableDef& v : d.variables) designed.insert("absorbers." + v.absorber);
  const auto check = [&](const PointRef& ref, const std::string& use) {
    const Index n = resolve_node(m, ref);
    const std::string& owner = m.origins.at(static_cast<std::size_t>(n)).key_path;
    if (designed.count(owner)) {
      throw input_error(ref.where, ref.name,
                        "a node of " + owner + ", which analyses[" + std::to_string(i) + "] (" +
                            a.name + ") designs; expected a point of the structure for its " + use +
                            " (the design starts from the structure without that absorber)");
    }
  };
  for (const std::string& set : d.loads) {
    for (const LoadDef& l : c.loads.at(set)) {
      if (l.kind != LoadDef::Kind::pressure && l.kind != LoadDef::Kind::base_motion)
        check(l.at, "loads");
    }
  }
  for (const OutputDef& o : d.outputs) check(o.at, "outputs");
  check_designed_on_moving_supports(c, a, i, d, m, designed);
}

/// Every point an analysis names, resolved on the model (the same resolve_node the run
/// uses), and its mode count.
void check_analysis(const Case& c, const AnalysisDef& a, std::size_t i, const BuiltModel& m,
                    Index n_free) {
  if (const auto* d = a.get_if<ModalAnalysisDef>(); d && !d->band_hz) {
    check_mode_count(a, i, d->modes, n_free);
  }
  if (const auto* d = a.get_if<HarmonicAnalysisDef>()) {
    check_mode_count(a, i, d->modes, n_free);
    check_outputs(m, d->outputs);
  }
  if (const auto* d = a.get_if<StaticAnalysisDef>()) check_outputs(m, d->outputs);
  if (const auto* d = a.get_if<OptimiseAnalysisDef>()) {
    check_outputs(m, d->outputs);
    check_design_points(c, a, i, *d, m);
  }
  if (const auto* d = a.get_if<SensitivityAnalysisDef>()) check_mode_count(a, i, d->modes, n_free);
  if (const auto* d = a.get_if<UpdateAnalysisDef>()) {
    check_mode_count(a, i, d->modes, n_free);
    for (const auto& t : d->targets) {
      for (const auto& [ref, dir] : t.shape_points) resolve_node(m, ref);
    }
  }
  if (const auto* d = a.get_if<IdentifyAnalysisDef>()) resolve_node(m, d->at);
  if (const auto* d = a.get_if<SimulateAnalysisDef>()) {
    for (const auto& r : d->random) resolve_node(m, r.at);
  }
}

}  // namespace

double Limits::memory_limit() const {
  return max_memory_bytes > 0 ? max_memory_bytes : machine_memory();
}

std::string Limits::describe() const {
  if (max_memory_bytes > 0) return format_bytes(max_memory_bytes) + " (--max-memory)";
  return format_bytes(machine_memory()) + " (the machine's memory; raise it with --max-memory)";
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000 && u < 6) bytes /= 1000, ++u;
  char buf[40];
  std::snprintf(buf, sizeof buf, bytes < 10 && u > 0 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
  return buf;
}

SizeEstimate check_model_size(const Case& c, const Limits& limits) {
  double elements = 0, nodes = 0;
  Contribution top;
  count_case(c, elements, nodes, top);
  const double dofs = 6 * nodes;
  SizeEstimate e{"the model", dofs * kBytesPerDof + elements * kBytesPerElement,
                 "about " + g(elements) + " elements and " + g(dofs) + " DOF"};
  if (e.bytes > limits.memory_limit()) {
    refuse(e, limits, top.where.file.empty() ? SourceLocation{c.file} : top.where, top.key);
  }
  return e;
}

std::vector<SizeEstimate> validate_model(const Case& c, const BuiltModel& m, const System& s,
                                         const Limits& limits) {
  const double n_full = s.constraints.n_full();
  std::vector<SizeEstimate> out;
  out.push_back(
      {"the model",
       n_full * kBytesPerDof +
           kBytesPerElement * static_cast<double>(m.model.beams.size() + m.model.shells.size()),
       g(static_cast<double>(m.model.beams.size() + m.model.shells.size())) + " elements and " +
           g(n_full) + " DOF"});
  for (const auto& [name, set] : c.loads) {
    resolve_loads(c, {name}, m);
    if (has_base_motion(c, {name})) resolve_base_motion(c, {name}, m, s);
  }
  for (std::size_t i = 0; i < c.analyses.size(); ++i) {
    check_analysis(c, c.analyses[i], i, m, s.constraints.n_reduced());
  }
  check_parameters(c, m);
  for (std::size_t i = 0; i < c.analyses.size(); ++i) {
    SizeEstimate e = analysis_estimate(c, c.analyses[i], s);
    e.bytes += out.front().bytes;  // the model stays in memory while the analysis runs
    if (e.bytes > limits.memory_limit()) {
      refuse(e, limits, c.analyses[i].where, "analyses[" + std::to_string(i) + "]");
    }
    if (!e.basis.empty()) out.push_back(std::move(e));
  }
  return out;
}

}  // namespace tmdfe::study
