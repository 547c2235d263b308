#include "mesh/vtu_writer.h"

#include <zlib.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/error.h"

namespace tmdfe::mesh {

static_assert(std::endian::native == std::endian::little,
              "the binary VTU blocks are written as the machine stores them (little-endian)");

int vtk_type_code(VtkCell cell) {
  switch (cell) {
    case VtkCell::vertex: return 1;    // VTK_VERTEX
    case VtkCell::line: return 3;      // VTK_LINE
    case VtkCell::triangle: return 5;  // VTK_TRIANGLE
    case VtkCell::quad: return 9;      // VTK_QUAD
    case VtkCell::quadratic_triangle: return 22;  // VTK_QUADRATIC_TRIANGLE
    case VtkCell::biquadratic_quad: return 28;    // VTK_BIQUADRATIC_QUAD
  }
  TMDFE_ASSERT(false);
  return 0;
}

const char* to_string(VtuFormat format) {
  switch (format) {
    case VtuFormat::ascii: return "ascii";
    case VtuFormat::binary: return "binary";
    case VtuFormat::zlib: return "zlib";
  }
  return "?";
}

bool parse_vtu_format(const std::string& name, VtuFormat& format) {
  for (VtuFormat f : {VtuFormat::ascii, VtuFormat::binary, VtuFormat::zlib}) {
    if (name == to_string(f)) {
      format = f;
      return true;
    }
  }
  return false;
}

namespace {

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// One DataArray: its XML attributes and its values, as text or as bytes.
struct Block {
  std::string type;  ///< Float64, Int64, UInt8
  std::string name;  ///< empty: no Name attribute
  int n_components = 1;
  std::string bytes;  ///< the values in memory order (binary formats)
  std::string text;   ///< the values as text (ascii)
};

template <class T>
void append_raw(std::string& bytes, const T* v, std::size_t n) {
  bytes.append(reinterpret_cast<const char*>(v), n * sizeof(T));
}

Block float_block(std::string name, int n_components, const double* v, std::size_t n,
                  bool ascii) {
  Block b{"Float64", std::move(name), n_components, {}, {}};
  if (!ascii) {
    append_raw(b.bytes, v, n);
    return b;
  }
  std::ostringstream out;
  out.precision(12);
  for (std::size_t i = 0; i < n; ++i) {
    out << v[i] << ((i + 1) % static_cast<std::size_t>(n_components) == 0 ? '\n' : ' ');
  }
  b.text = out.str();
  return b;
}

template <class T>
Block int_block(const char* type, std::string name, const std::vector<T>& v, bool ascii) {
  Block b{type, std::move(name), 1, {}, {}};
  if (!ascii) {
    append_raw(b.bytes, v.data(), v.size());
    return b;
  }
  std::ostringstream out;
  for (T x : v) out << static_cast<long long>(x) << '\n';
  b.text = out.str();
  return b;
}

/// The appended-data form of a compressed block, vtkZLibDataCompressor's layout: UInt64
/// [n_blocks, block size, last block size, compressed size of each block], then the
/// compressed blocks. (Uncompressed: UInt64 byte count, then the bytes.)
std::string compressed(const std::string& raw, int level) {
  std::string out;
  constexpr std::uint64_t kBlock = 1 << 20;
  const std::uint64_t n_blocks = (raw.size() + kBlock - 1) / kBlock;
  std::vector<std::uint64_t> header{n_blocks, kBlock,
                                    raw.empty() ? 0 : raw.size() - (n_blocks - 1) * kBlock};
  std::string data;
  for (std::uint64_t k = 0; k < n_blocks; ++k) {
    const std::uint64_t size = std::min<std::uint64_t>(kBlock, raw.size() - k * kBlock);
    uLongf out_size = compressBound(size);
    std::string buf(out_size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(buf.data()), &out_size,
                  reinterpret_cast<const Bytef*>(raw.data() + k * kBlock), size,
                  level) != Z_OK) {
      throw std::runtime_error("zlib compression failed");
    }
    header.push_back(out_size);
    data.append(buf.data(), out_size);
  }
  append_raw(out, header.data(), header.size());
  return out + data;
}

/// The blocks of `data` in file order: points, connectivity, offsets, types, point data, cell
/// data (the counts of the last two groups: n_point_data, n_cell_data).
std::vector<Block> blocks_of(const VtuData& data, bool ascii) {
  std::vector<Block> blocks;
  blocks.push_back(float_block("", 3, data.points.empty() ? nullptr : data.points[0].data(),
                               3 * data.points.size(), ascii));
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  for (const VtuCell& c : data.cells) {
    for (Index n : c.nodes) connectivity.push_back(n);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(static_cast<std::uint8_t>(vtk_type_code(c.type)));
  }
  blocks.push_back(int_block("Int64", "connectivity", connectivity, ascii));
  blocks.push_back(int_block("Int64", "offsets", offsets, ascii));
  blocks.push_back(int_block("UInt8", "types", types, ascii));
  auto arrays = [&](const std::vector<VtuArray>& list, std::size_t n_items) {
    for (const VtuArray& a : list) {
      TMDFE_ASSERT(a.values.size() == n_items * static_cast<std::size_t>(a.n_components));
      blocks.push_back(
          float_block(a.name, a.n_components, a.values.data(), a.values.size(), ascii));
    }
  };
  arrays(data.point_data, data.points.size());
  arrays(data.cell_data, data.cells.size());
  return blocks;
}

static_assert(sizeof(Vec3) == 3 * sizeof(double), "points are written as 3 doubles each");

}  // namespace

void write_vtu(const std::filesystem::path& path, const VtuData& data,
               const VtuOptions& options) {
  const bool ascii = options.format == VtuFormat::ascii;
  std::vector<Block> blocks = blocks_of(data, ascii);
  std::vector<std::string> appended;
  std::size_t offset = 0;
  std::ostringstream xml;
  auto array = [&](std::size_t i) {
    Block& b = blocks[i];
    xml << "        <DataArray type=\"" << b.type << "\"";
    if (!b.name.empty()) xml << " Name=\"" << xml_escaped(b.name) << "\"";
    if (b.n_components != 1 || b.type == "Float64") {
      xml << " NumberOfComponents=\"" << b.n_components << "\"";
    }
    if (ascii) {
      xml << " format=\"ascii\">\n" << b.text << "        </DataArray>\n";
      return;
    }
    xml << " format=\"appended\" offset=\"" << offset << "\"/>\n";
    if (options.format == VtuFormat::binary) {
      offset += sizeof(std::uint64_t) + b.bytes.size();  // written from b.bytes below
      return;
    }
    appended.push_back(compressed(b.bytes, options.zlib_level));
    std::string().swap(b.bytes);
    offset += appended.back().size();
  };
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\""
      << " header_type=\"UInt64\""
      << (options.format == VtuFormat::zlib ? " compressor=\"vtkZLibDataCompressor\"" : "")
      << ">\n  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << data.points.size() << "\" NumberOfCells=\""
      << data.cells.size() << "\">\n      <Points>\n";
  array(0);
  xml << "      </Points>\n      <Cells>\n";
  for (std::size_t i = 1; i <= 3; ++i) array(i);
  xml << "      </Cells>\n      <PointData>\n";
  std::size_t i = 4;
  for (std::size_t k = 0; k < data.point_data.size(); ++k) array(i++);
  xml << "      </PointData>\n      <CellData>\n";
  for (std::size_t k = 0; k < data.cell_data.size(); ++k) array(i++);
  xml << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n";

  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << xml.str();
  if (!ascii) {
    out << "  <AppendedData encoding=\"raw\">\n   _";
    for (const std::string& a : appended) out.write(a.data(), static_cast<std::streamsize>(a.size()));
    if (options.format == VtuFormat::binary) {
      for (const Block& b : blocks) {
        const std::uint64_t n = b.bytes.size();
        out.write(reinterpret_cast<const char*>(&n), sizeof n);
        out.write(b.bytes.data(), static_cast<std::streamsize>(n));
      }
    }
    out << "\n  </AppendedData>\n";
  }
  out << "</VTKFile>\n";
  out.close();  // the last buffer is written here: a full disk shows only now
  if (!out) throw std::runtime_error("error writing " + path.string());
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out.precision(12);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    out << "    <DataSet timestep=\"" << e.timestep << "\" group=\"\" part=\"0\" file=\""
        << xml_escaped(e.file) << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  out.close();
  if (!out) throw std::runtime_error("error writing " + path.string());
}

}  // namespace tmdfe::mesh
