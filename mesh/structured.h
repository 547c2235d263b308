#pragma once
/// \file Structured mesh generators: rectangular plates (quads, or triangles by splitting
/// each quad), straight beam lines, cylindrical panels. They add nodes to a Mesh and return
/// the grid of node indices plus plain connectivity (the mesh layer knows no element types).
/// Element node order is counter-clockwise about the surface normal stated per generator.
#include <array>
#include <cstdint>
#include <vector>

#include "common/types.h"
#include "mesh/mesh.h"

namespace tmdfe::mesh {

/// Nodes of an (order·nx+1) × (order·ny+1) grid and its nx × ny cells.
struct StructuredGrid {
  int nx = 0, ny = 0;
  int order = 1;  ///< 2: 9-node cells, node lines at the cell mid-sides too
  std::vector<Index> nodes;                    ///< node(i, j) = nodes[j·(order·nx+1) + i]
  std::vector<std::array<Index, 4>> quads;     ///< empty when triangles or order 2 were asked
  std::vector<std::array<Index, 3>> triangles; ///< two per cell, split along (i,j)–(i+1,j+1)
  /// Order 2: corners (counter-clockwise), mid-sides 12 23 34 41, centre (Gmsh order).
  std::vector<std::array<Index, 9>> quads9;
  Index node(int i, int j) const {
    return nodes[static_cast<std::size_t>(j) * (order * nx + 1) + i];
  }
};

struct PlateOptions {
  bool triangles = false;
  /// 9-node cells (quads9; not with triangles). Distortion moves the cell corners; mid-side
  /// nodes stay at the midpoints of the straight edges and the centre at the corners' mean.
  bool quadratic = false;
  /// Interior nodes moved in the plane by up to distortion·(cell size) along each edge
  /// direction (uniform, from `seed`; deterministic). 0: regular grid. Keep < 0.5.
  double distortion = 0.0;
  std::uint32_t seed = 1;
};

/// Plate x(i, j) = origin + (i/nx)·edge_a + (j/ny)·edge_b (m), normal along edge_a × edge_b.
StructuredGrid rectangular_plate(Mesh& mesh, const Vec3& origin, const Vec3& edge_a,
                                 const Vec3& edge_b, int nx, int ny, const PlateOptions& opts = {});

/// Cylindrical panel about the x axis: x(i, j) = (x0 + L·i/nx, R sin φ_j, R cos φ_j) with
/// φ_j = φ_min + (φ_max − φ_min)·j/ny (rad; φ = 0 is the crown, +z). Normal outward (radial).
StructuredGrid cylindrical_panel(Mesh& mesh, double radius, double x0, double length,
                                 double phi_min, double phi_max, int nx, int nphi,
                                 bool triangles = false);

/// Straight line of n segments from a to b. first/last ≥ 0 reuse existing nodes at the ends
/// (their coordinates are not checked against a, b).
struct LineMesh {
  std::vector<Index> nodes;                  ///< n+1, from a to b
  std::vector<std::array<Index, 2>> segments;
};
LineMesh beam_line(Mesh& mesh, const Vec3& a, const Vec3& b, int n, Index first = -1,
                   Index last = -1);

}  // namespace tmdfe::mesh
