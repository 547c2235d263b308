// libFuzzer target: the Gmsh MSH 4.1 reader (mesh::parse_gmsh) with its geometry checks. The
// input's length picks skip_unsupported (odd: skip). Only InputError may come out.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "common/error.h"
#include "mesh/gmsh_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tmdfe::mesh::GmshReadOptions options;
  options.skip_unsupported = size % 2 == 1;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)tmdfe::mesh::parse_gmsh(in, "fuzz.msh", options);
  } catch (const tmdfe::InputError&) {
  }
  return 0;
}
