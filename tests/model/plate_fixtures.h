#pragma once
// Plate and shell models built in code for the plate/shell verification tests.
#include <vector>

#include "fem/model.h"
#include "mesh/structured.h"
#include "model_fixtures.h"

namespace tmdfe::testing {

struct PlateModel {
  fem::Model model;
  mesh::StructuredGrid grid;
};

/// Plate a × b in the x–y plane from the origin, nx × ny cells, one Shell per cell (or two
/// triangles), no supports.
inline PlateModel make_plate(double a, double b, int nx, int ny, double t, const fem::Material& mat,
                             const mesh::PlateOptions& opts = {}) {
  PlateModel p;
  p.grid = mesh::rectangular_plate(p.model.mesh, Vec3::Zero(), Vec3(a, 0, 0), Vec3(0, b, 0), nx,
                                   ny, opts);
  auto add = [&](std::array<Index, 4> nodes) {
    fem::Shell s;
    s.nodes = nodes;
    s.thickness = t;
    s.material = mat;
    p.model.shells.push_back(s);
  };
  for (const auto& q : p.grid.quads) add(q);
  for (const auto& tr : p.grid.triangles) add({tr[0], tr[1], tr[2], -1});
  return p;
}

inline void fix(fem::Model& m, Index node, std::initializer_list<int> comps) {
  for (int c : comps) m.fixed.push_back({node, c});
}

}  // namespace tmdfe::testing
