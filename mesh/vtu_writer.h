#pragma once
/// \file VTK XML UnstructuredGrid (.vtu) writer that ParaView opens: points, cells of any VTK
/// type, and named point- and cell-data arrays (scalars or 3-vectors); ASCII (for reading by
/// eye), or binary in one appended raw block (header_type UInt64), optionally zlib-compressed
/// (vtkZLibDataCompressor); and the ParaView data collection (.pvd) that makes a series of
/// .vtu files one animation (one timestep per file). The VTK XML format is hand-written: VTK
/// itself is a large dependency for a few hundred bytes of XML around raw arrays, and its
/// file format is documented ("VTK File Formats", VTK User's Guide, XML formats).
#include <filesystem>
#include <string>
#include <vector>

#include "common/types.h"

namespace tmdfe::mesh {

/// Cell kinds used by tmdfe (the VTK type code of each: vtk_type_code). The second-order cells
/// take their nodes in Gmsh order (corners, mid-sides, centre), which is VTK's order for them too.
enum class VtkCell : int {
  vertex = 1,
  line = 3,
  triangle = 5,
  quad = 9,
  quadratic_triangle = 22,  ///< VTK_QUADRATIC_TRIANGLE, 6 nodes
  biquadratic_quad = 28     ///< VTK_BIQUADRATIC_QUAD, 9 nodes
};

/// The VTK cell type code (vtkCellType.h) of a cell kind: the one place that maps them.
int vtk_type_code(VtkCell cell);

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

enum class VtuFormat {
  ascii,   ///< every number as text (12 significant digits): slow and large, for debugging
  binary,  ///< appended raw little-endian data, UInt64 block headers: exact and fast
  zlib,    ///< as binary, each array zlib-compressed in blocks of 1 MiB
};

/// "ascii", "binary", "zlib".
const char* to_string(VtuFormat format);
/// The format of a name of to_string; false if the name is none of them.
bool parse_vtu_format(const std::string& name, VtuFormat& format);

struct VtuOptions {
  VtuFormat format = VtuFormat::binary;
  int zlib_level = 1;  ///< 1 (fastest) .. 9 (smallest); zlib only
};

/// Writes `data` to `path`. Throws std::runtime_error if the file cannot be written.
void write_vtu(const std::filesystem::path& path, const VtuData& data,
               const VtuOptions& options = {});

/// One dataset of a .pvd collection: its time value and its file (relative to the .pvd).
struct PvdEntry {
  double timestep = 0;
  std::string file;
};

/// Writes a ParaView data collection (.pvd) of the entries, in order. Throws
/// std::runtime_error if the file cannot be written.
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

}  // namespace tmdfe::mesh
