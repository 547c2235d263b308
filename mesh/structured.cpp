#include "mesh/structured.h"

#include <cmath>
#include <random>

#include "common/error.h"

namespace tmdfe::mesh {

namespace {

/// Cells of the grid: quads (i,j), (i+1,j), (i+1,j+1), (i,j+1), or two triangles each.
void add_cells(StructuredGrid& g, bool triangles) {
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const Index a = g.node(i, j), b = g.node(i + 1, j), c = g.node(i + 1, j + 1),
                  d = g.node(i, j + 1);
      if (triangles) {
        g.triangles.push_back({a, b, c});
        g.triangles.push_back({a, c, d});
      } else {
        g.quads.push_back({a, b, c, d});
      }
    }
  }
}

/// Uniform in [−1, 1] from the raw 32-bit engine output (same on every platform, unlike
/// std::uniform_real_distribution).
double unit_uniform(std::mt19937& gen) { return 2.0 * (gen() / 4294967295.0) - 1.0; }

}  // namespace

StructuredGrid rectangular_plate(Mesh& mesh, const Vec3& origin_in, const Vec3& edge_a,
                                 const Vec3& edge_b, int nx, int ny, const PlateOptions& opts) {
  TMDFE_ASSERT(nx >= 1 && ny >= 1);
  TMDFE_ASSERT(!(opts.quadratic && opts.triangles));
  const Vec3 origin = origin_in;  // may refer to a mesh coordinate (see beam_line)
  StructuredGrid g;
  g.nx = nx;
  g.ny = ny;
  g.order = opts.quadratic ? 2 : 1;
  std::mt19937 gen(opts.seed);
  const Vec3 da = edge_a / nx, db = edge_b / ny;
  // Corner positions first (the random sequence is the same for either order).
  std::vector<Vec3> corner;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      Vec3 x = origin + i * da + j * db;
      if (opts.distortion != 0.0 && i > 0 && i < nx && j > 0 && j < ny) {
        const double s = unit_uniform(gen), t = unit_uniform(gen);
        x += opts.distortion * (s * da + t * db);
      }
      corner.push_back(x);
    }
  }
  auto c = [&](int i, int j) -> const Vec3& { return corner[j * (nx + 1) + i]; };
  const int o = g.order;
  for (int j = 0; j <= o * ny; ++j) {
    for (int i = 0; i <= o * nx; ++i) {
      const int i0 = i / o, j0 = j / o, i1 = (i + o - 1) / o, j1 = (j + o - 1) / o;
      // Order 2: the mean of the corners around a mid-side (2) or centre (4) node.
      g.nodes.push_back(mesh.add_node(0.25 * (c(i0, j0) + c(i1, j0) + c(i0, j1) + c(i1, j1))));
    }
  }
  if (o == 1) {
    add_cells(g, opts.triangles);
    return g;
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = 2 * i, b = 2 * j;
      g.quads9.push_back({g.node(a, b), g.node(a + 2, b), g.node(a + 2, b + 2), g.node(a, b + 2),
                          g.node(a + 1, b), g.node(a + 2, b + 1), g.node(a + 1, b + 2),
                          g.node(a, b + 1), g.node(a + 1, b + 1)});
    }
  }
  return g;
}

StructuredGrid cylindrical_panel(Mesh& mesh, double radius, double x0, double length,
                                 double phi_min, double phi_max, int nx, int nphi,
                                 bool triangles) {
  TMDFE_ASSERT(nx >= 1 && nphi >= 1 && radius > 0.0);
  StructuredGrid g;
  g.nx = nx;
  g.ny = nphi;
  for (int j = 0; j <= nphi; ++j) {
    const double phi = phi_min + (phi_max - phi_min) * j / nphi;
    for (int i = 0; i <= nx; ++i) {
      g.nodes.push_back(
          mesh.add_node(Vec3(x0 + length * i / nx, radius * std::sin(phi), radius * std::cos(phi))));
    }
  }
  add_cells(g, triangles);
  return g;
}

LineMesh beam_line(Mesh& mesh, const Vec3& a_in, const Vec3& b_in, int n, Index first,
                   Index last) {
  TMDFE_ASSERT(n >= 1);
  // Copies: a and b may be references into the mesh's own coordinates, which add_node moves.
  const Vec3 a = a_in, b = b_in;
  LineMesh l;
  for (int i = 0; i <= n; ++i) {
    if (i == 0 && first >= 0) {
      l.nodes.push_back(first);
    } else if (i == n && last >= 0) {
      l.nodes.push_back(last);
    } else {
      l.nodes.push_back(mesh.add_node(a + (b - a) * (static_cast<double>(i) / n)));
    }
  }
  for (int i = 0; i < n; ++i) l.segments.push_back({l.nodes[i], l.nodes[i + 1]});
  return l;
}

}  // namespace tmdfe::mesh
