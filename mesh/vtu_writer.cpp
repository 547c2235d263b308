#include "mesh/vtu_writer.h"

#include <fstream>
#include <stdexcept>

#include "common/error.h"

namespace tmdfe::mesh {

namespace {

void write_array(std::ofstream& out, const VtuArray& a, std::size_t n_items) {
  TMDFE_ASSERT(a.values.size() == n_items * static_cast<std::size_t>(a.n_components));
  out << "        <DataArray type=\"Float64\" Name=\"" << a.name
      << "\" NumberOfComponents=\"" << a.n_components << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    out << a.values[i] << ((i + 1) % a.n_components == 0 ? '\n' : ' ');
  }
  out << "        </DataArray>\n";
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const VtuData& data) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out.precision(12);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << data.points.size() << "\" NumberOfCells=\""
      << data.cells.size() << "\">\n";
  out << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : data.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "        </DataArray>\n      </Points>\n      <Cells>\n";
  out << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : data.cells) {
    for (Index n : c.nodes) out << n << ' ';
    out << '\n';
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (const auto& c : data.cells) out << (offset += c.nodes.size()) << '\n';
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const auto& c : data.cells) out << static_cast<int>(c.type) << '\n';
  out << "        </DataArray>\n      </Cells>\n";
  out << "      <PointData>\n";
  for (const auto& a : data.point_data) write_array(out, a, data.points.size());
  out << "      </PointData>\n      <CellData>\n";
  for (const auto& a : data.cell_data) write_array(out, a, data.cells.size());
  out << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  out.close();  // the last buffer is written here: a full disk shows only now
  if (!out) throw std::runtime_error("error writing " + path.string());
}

}  // namespace tmdfe::mesh
