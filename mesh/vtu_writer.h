#pragma once
/// \file VTK XML UnstructuredGrid (.vtu, ASCII) writer that ParaView opens: points, cells
/// of any VTK type, and named point-data arrays (scalars or 3-vectors).
#include <filesystem>
#include <string>
#include <vector>

#include "common/types.h"

namespace tmdfe::mesh {

/// VTK cell type codes used by tmdfe. The second-order cells take their nodes in Gmsh
/// order (corners, mid-sides, centre), which is VTK's order for them too.
enum class VtkCell : int {
  vertex = 1,
  line = 3,
  triangle = 5,
  quad = 9,
  quadratic_triangle = 22,  ///< VTK_QUADRATIC_TRIANGLE, 6 nodes
  biquadratic_quad = 28     ///< VTK_BIQUADRATIC_QUAD, 9 nodes
};

struct VtuCell {
  VtkCell type;
  std::vector<Index> nodes;
};

struct VtuArray {
  std::string name;
  int n_components = 1;        ///< 1 or 3
  std::vector<double> values;  ///< n_points * n_components, point-major
};

struct VtuData {
  std::vector<Vec3> points;
  std::vector<VtuCell> cells;
  std::vector<VtuArray> point_data;
  std::vector<VtuArray> cell_data;
};

/// Writes `data` to `path`. Throws std::runtime_error if the file cannot be written.
void write_vtu(const std::filesystem::path& path, const VtuData& data);

}  // namespace tmdfe::mesh
