/// \file The .vtu and .pvd files of the modal, harmonic and static runs.
#include "study/results/write_vtu.h"

#include <complex>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "fem/model.h"

namespace tmdfe::study::detail {

mesh::VtuData model_geometry(const fem::Model& model) {
  mesh::VtuData v;
  v.points = model.mesh.coordinates();
  mesh::VtuArray kind{"kind", 1, {}};
  auto add = [&](mesh::VtkCell t, std::vector<Index> nodes, double k) {
    v.cells.push_back({t, std::move(nodes)});
    kind.values.push_back(k);
  };
  for (const auto& b : model.beams) add(mesh::VtkCell::line, {b.n1, b.n2}, 0);
  for (const auto& l : model.links) add(mesh::VtkCell::line, {l.master, l.slave}, 1);
  for (const auto& s : model.springs) {
    if (s.n2 >= 0) add(mesh::VtkCell::line, {s.n1, s.n2}, 2);
    else add(mesh::VtkCell::vertex, {s.n1}, 2);
  }
  for (const auto& p : model.masses) add(mesh::VtkCell::vertex, {p.node}, 3);
  for (const auto& sh : model.shells) {
    if (sh.n_nodes() == 9) {
      add(mesh::VtkCell::biquadratic_quad, {sh.nodes.data(), sh.nodes.data() + 9}, 4);
    } else if (sh.n_nodes() == 6) {  // Gmsh and VTK order agree: corners, mid-sides 12 23 31
      add(mesh::VtkCell::quadratic_triangle, {sh.nodes.data(), sh.nodes.data() + 6}, 4);
    } else if (sh.is_triangle()) {
      add(mesh::VtkCell::triangle, {sh.nodes[0], sh.nodes[1], sh.nodes[2]}, 4);
    } else {
      add(mesh::VtkCell::quad, {sh.nodes[0], sh.nodes[1], sh.nodes[2], sh.nodes[3]}, 4);
    }
  }
  v.cell_data.push_back(std::move(kind));
  return v;
}

namespace {

/// The 3-vector point array `name` of components first..first+2 of every node in `u` (a
/// full DOF vector, 6 per node; real or imaginary part for complex u).
template <class V, class Part>
mesh::VtuArray node_vectors(const std::string& name, const fem::Model& model, const V& u,
                            int first, Part part) {
  const Index n = model.mesh.n_nodes();
  mesh::VtuArray a{name, 3, {}};
  a.values.reserve(static_cast<std::size_t>(3 * n));
  for (Index k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) a.values.push_back(part(u(fem::dof_index(k, first + c))));
  }
  return a;
}

const auto kReal = [](auto z) { return static_cast<double>(std::real(z)); };
const auto kImag = [](auto z) { return static_cast<double>(std::imag(z)); };

/// "NN" with at least two digits and as many as `count` needs.
std::string step_number(std::size_t i, std::size_t count) {
  std::size_t width = 2;
  for (std::size_t c = count; c >= 100; c /= 10) ++width;
  const std::string digits = std::to_string(i);
  return std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
}

/// One .vtu per step in folder/ (the geometry with the arrays `arrays(i)` gives) and the .pvd
/// listing them at `steps`; adds their names to `files`. Written one at a time: a large
/// model's shapes are never all copied at once.
void write_series(AtomicOutput& out, VtuFiles& files, const std::string& prefix,
                  const mesh::VtuData& geometry, const std::vector<double>& steps,
                  const std::function<std::vector<mesh::VtuArray>(std::size_t)>& arrays,
                  const mesh::VtuOptions& options) {
  std::filesystem::create_directories(out.path(files.folder));
  std::vector<mesh::PvdEntry> entries;
  files.all.push_back(files.pvd);
  mesh::VtuData one = geometry;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string name =
        files.folder + "/" + prefix + "_" + step_number(i + 1, steps.size()) + ".vtu";
    one.point_data = arrays(i);
    mesh::write_vtu(out.path(name), one, options);
    entries.push_back({steps[i], name});
    files.all.push_back(name);
  }
  mesh::write_pvd(out.path(files.pvd), entries);
}

/// files.vtu with the arrays of every step, each named "labels[i] <name>", then the series
/// of write_series (the arrays `arrays(i)` as they are, one .vtu per step).
void write_steps(AtomicOutput& out, VtuFiles& files, const std::string& prefix,
                 const fem::Model& model, const std::vector<std::string>& labels,
                 const std::vector<double>& steps,
                 const std::function<std::vector<mesh::VtuArray>(std::size_t)>& arrays,
                 const mesh::VtuOptions& options) {
  const mesh::VtuData geometry = model_geometry(model);
  mesh::VtuData all = geometry;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    for (mesh::VtuArray& a : arrays(i)) {
      a.name = labels[i] + " " + a.name;
      all.point_data.push_back(std::move(a));
    }
  }
  mesh::write_vtu(out.path(files.vtu), all, options);
  files.all.push_back(files.vtu);
  all = {};
  write_series(out, files, prefix, geometry, steps, arrays, options);
}

}  // namespace

VtuFiles write_mode_shape_files(AtomicOutput& out, const fem::Model& model, const ModalRun& run,
                                const mesh::VtuOptions& options) {
  VtuFiles files{run.name + ".vtu", run.name + ".pvd", run.name + "_mode_shapes", {}};
  std::vector<std::string> labels;
  std::vector<double> steps;
  for (Index i = 0; i < run.modes_full.cols(); ++i) {
    char label[64];
    std::snprintf(label, sizeof label, "mode %02d (%.4g Hz)", static_cast<int>(i + 1),
                  run.result.frequencies_hz(i));
    labels.push_back(label);
    steps.push_back(static_cast<double>(i + 1));
  }
  write_steps(out, files, "mode", model, labels, steps, [&](std::size_t i) {
    const auto u = run.modes_full.col(static_cast<Index>(i));
    return std::vector<mesh::VtuArray>{node_vectors("displacement", model, u, 0, kReal),
                                       node_vectors("rotation", model, u, 3, kReal)};
  }, options);
  return files;
}

VtuFiles write_ods_files(AtomicOutput& out, const fem::Model& model, const HarmonicRun& run,
                         const mesh::VtuOptions& options) {
  VtuFiles files{run.name + "_ods.vtu", run.name + "_ods.pvd", run.name + "_ods", {}};
  std::vector<std::string> labels;
  std::vector<double> steps;
  for (const OdsShape& o : run.ods) {
    char label[64];
    std::snprintf(label, sizeof label, "ODS %.4g Hz", o.frequency_hz);
    labels.push_back(label);
    steps.push_back(o.frequency_hz);
  }
  write_steps(out, files, "ods", model, labels, steps, [&](std::size_t i) {
    const auto& u = run.ods[i].u_full;
    return std::vector<mesh::VtuArray>{node_vectors("real displacement", model, u, 0, kReal),
                                       node_vectors("imag displacement", model, u, 0, kImag)};
  }, options);
  return files;
}

VtuFiles write_static_files(AtomicOutput& out, const fem::Model& model, const StaticRun& run,
                            const mesh::VtuOptions& options) {
  VtuFiles files{run.name + ".vtu", "", "", {}};
  mesh::VtuData v = model_geometry(model);
  v.point_data.push_back(node_vectors("displacement", model, run.u_full, 0, kReal));
  v.point_data.push_back(node_vectors("rotation", model, run.u_full, 3, kReal));
  mesh::write_vtu(out.path(files.vtu), v, options);
  files.all.push_back(files.vtu);
  return files;
}

}  // namespace tmdfe::study::detail
