#include "fem/parameters.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace tmdfe::fem {

namespace {

/// The one value shared by every listed entry (relative spread ≤ 1e-12), else
/// std::invalid_argument naming what differs.
double common_value(const std::vector<double>& values, const std::string& name, const char* what) {
  if (values.empty()) throw std::invalid_argument(name + ": no element to act on");
  const double v0 = values.front();
  for (double v : values) {
    if (std::abs(v - v0) > 1e-12 * std::max(std::abs(v0), std::abs(v))) {
      throw std::invalid_argument(name + ": the elements have different " + what + " (" +
                                  std::to_string(v0) + " and " + std::to_string(v) +
                                  "); expected one value for all of them");
    }
  }
  return v0;
}

GlobalMatrices assemble_at(Model& work, const ModelParameter& p, double v) {
  p.set(work, v);
  return assemble(parameter_submodel(work, p));
}

/// a·A + b·B for every matrix but G (all on one pattern: the sub-model's).
GlobalMatrices combine(const GlobalMatrices& A, double a, const GlobalMatrices& B, double b) {
  GlobalMatrices out;
  out.K = a * A.K + b * B.K;
  out.M = a * A.M + b * B.M;
  out.C = a * A.C + b * B.C;
  out.Kh = a * A.Kh + b * B.Kh;
  return out;
}

}  // namespace

double parameter_value(const Model& model, const ModelParameter& p) {
  return p.get ? p.get(model) : p.value;
}

Model parameter_submodel(const Model& model, const ModelParameter& p) {
  Model sub;
  // Coordinates only: the names and node sets play no part in assembly.
  for (const Vec3& x : model.mesh.coordinates()) sub.mesh.add_node(x);
  for (Index i : p.beams) sub.beams.push_back(model.beams[i]);
  for (Index i : p.shells) sub.shells.push_back(model.shells[i]);
  for (Index i : p.masses) sub.masses.push_back(model.masses[i]);
  for (Index i : p.springs) sub.springs.push_back(model.springs[i]);
  return sub;
}

Model with_parameter(const Model& model, const ModelParameter& p, double value) {
  Model out = model;
  p.set(out, value);
  return out;
}

GlobalMatrices parameter_derivative(const Model& model, const ModelParameter& p) {
  return parameter_derivative(model, p, parameter_value(model, p));
}

GlobalMatrices parameter_derivative(const Model& model, const ModelParameter& p, double p0) {
  // `set` addresses entries by their index in the whole model, so it acts on a full copy;
  // only the listed entries are then assembled.
  Model work = model;
  GlobalMatrices d;
  if (p.linear) {
    // Affine: A(p0 + s) − A(p0) = s ∂A/∂p exactly.
    const double s = p0 != 0 ? p0 : 1.0;
    const GlobalMatrices a1 = assemble_at(work, p, p0 + s);
    const GlobalMatrices a0 = assemble_at(work, p, p0);
    d = combine(a1, 1.0 / s, a0, -1.0 / s);
  } else {
    // f' ≈ (−f(p+2h) + 8f(p+h) − 8f(p−h) + f(p−2h)) / 12h: truncation O(h⁴).
    const double h = 1e-3 * (p0 != 0 ? std::abs(p0) : 1.0);
    const GlobalMatrices ap2 = assemble_at(work, p, p0 + 2 * h);
    const GlobalMatrices ap1 = assemble_at(work, p, p0 + h);
    const GlobalMatrices am1 = assemble_at(work, p, p0 - h);
    const GlobalMatrices am2 = assemble_at(work, p, p0 - 2 * h);
    const GlobalMatrices inner = combine(ap1, 8.0, am1, -8.0);
    const GlobalMatrices outer = combine(am2, 1.0, ap2, -1.0);
    d = combine(inner, 1.0 / (12 * h), outer, 1.0 / (12 * h));
  }
  const Index n = model.n_dofs();
  d.G.resize(n, n);
  for (SparseMatrix* a : {&d.K, &d.M, &d.C, &d.Kh}) a->prune(0.0);
  return d;
}

namespace {
/// E or ρ of the listed beams and shells: K (E) or M (ρ) is linear in it.
ModelParameter material_parameter(const Model& model, const std::vector<Index>& beams,
                                  const std::vector<Index>& shells, double Material::*field,
                                  std::string name, const char* unit, const char* what) {
  std::vector<double> v;
  for (Index i : beams) v.push_back(model.beams[i].material.*field);
  for (Index i : shells) v.push_back(model.shells[i].material.*field);
  ModelParameter p;
  p.name = std::move(name);
  p.unit = unit;
  p.value = common_value(v, p.name, what);
  p.beams = beams;
  p.shells = shells;
  p.linear = true;
  p.set = [beams, shells, field](Model& m, double x) {
    for (Index i : beams) m.beams[i].material.*field = x;
    for (Index i : shells) m.shells[i].material.*field = x;
  };
  p.get = [beams, shells, field](const Model& m) {
    return beams.empty() ? m.shells[shells.front()].material.*field
                         : m.beams[beams.front()].material.*field;
  };
  return p;
}
}  // namespace

ModelParameter youngs_modulus_parameter(const Model& model, const std::vector<Index>& beams,
                                        const std::vector<Index>& shells, std::string name) {
  return material_parameter(model, beams, shells, &Material::E, std::move(name), "Pa", "E");
}

ModelParameter density_parameter(const Model& model, const std::vector<Index>& beams,
                                 const std::vector<Index>& shells, std::string name) {
  return material_parameter(model, beams, shells, &Material::rho, std::move(name), "kg/m^3",
                            "densities");
}

ModelParameter shell_thickness_parameter(const Model& model, const std::vector<Index>& shells,
                                         double offset_per_thickness, std::string name) {
  std::vector<double> v, offsets;
  for (Index i : shells) {
    v.push_back(model.shells[i].thickness);
    offsets.push_back(model.shells[i].offset);
  }
  ModelParameter p;
  p.name = std::move(name);
  p.unit = "m";
  p.value = common_value(v, p.name, "thicknesses");
  p.shells = shells;
  const double t0 = p.value;
  p.set = [shells, offsets, t0, offset_per_thickness](Model& m, double t) {
    for (std::size_t k = 0; k < shells.size(); ++k) {
      Shell& s = m.shells[shells[k]];
      s.thickness = t;
      s.offset = offsets[k] + offset_per_thickness * (t - t0);
    }
  };
  p.get = [first = shells.front()](const Model& m) { return m.shells[first].thickness; };
  return p;
}

ModelParameter section_parameter(const Model& model, const std::vector<Index>& beams, double value,
                                 std::function<SectionProperties(Index, double)> recompute,
                                 std::string name) {
  if (beams.empty()) throw std::invalid_argument(name + ": no beam to act on");
  (void)model;
  ModelParameter p;
  p.name = std::move(name);
  p.unit = "m";
  p.value = value;
  p.beams = beams;
  p.set = [beams, recompute = std::move(recompute)](Model& m, double v) {
    for (Index i : beams) m.beams[i].section = recompute(i, v);
  };
  return p;
}

ModelParameter spring_parameter(const Model& model, const std::vector<Index>& springs,
                                int component, std::string name) {
  if (component < 0 || component > 5) {
    throw std::invalid_argument(name + ": spring component must be 0..5");
  }
  std::vector<double> v;
  for (Index i : springs) v.push_back(model.springs[i].k(component));
  ModelParameter p;
  p.name = std::move(name);
  p.unit = component < 3 ? "N/m" : "N*m/rad";
  p.value = common_value(v, p.name, "stiffnesses");
  p.springs = springs;
  p.linear = true;
  p.set = [springs, component](Model& m, double k) {
    for (Index i : springs) m.springs[i].k(component) = k;
  };
  p.get = [first = springs.front(), component](const Model& m) {
    return m.springs[first].k(component);
  };
  return p;
}

ModelParameter mass_parameter(const Model& model, const std::vector<Index>& masses,
                              std::string name) {
  std::vector<double> v;
  for (Index i : masses) v.push_back(model.masses[i].mass);
  ModelParameter p;
  p.name = std::move(name);
  p.unit = "kg";
  p.value = common_value(v, p.name, "masses");
  p.masses = masses;
  p.linear = true;
  p.set = [masses](Model& m, double mass) {
    for (Index i : masses) m.masses[i].mass = mass;
  };
  p.get = [first = masses.front()](const Model& m) { return m.masses[first].mass; };
  return p;
}

ModelParameter inertia_parameter(const Model& model, Index mass, int axis, std::string name) {
  if (axis < 0 || axis > 2) throw std::invalid_argument(name + ": inertia axis must be 0..2");
  ModelParameter p;
  p.name = std::move(name);
  p.unit = "kg*m^2";
  p.value = model.masses.at(mass).inertia(axis, axis);
  p.masses = {mass};
  p.linear = true;
  p.set = [mass, axis](Model& m, double I) { m.masses[mass].inertia(axis, axis) = I; };
  p.get = [mass, axis](const Model& m) { return m.masses[mass].inertia(axis, axis); };
  return p;
}

}  // namespace tmdfe::fem
