# Nodes, named sets, the VTU writer and the structured generators (plates, beam lines,
# cylindrical panels).
tmdfe_library(tmdfe_mesh tmdfe::mesh mesh
  SOURCES mesh.cpp vtu_writer.cpp structured.cpp
  PUBLIC tmdfe::common
  PRIVATE ZLIB::ZLIB)
# Gmsh MSH 4.1 import, node selection and the parametric cantilevered-platform generator.
tmdfe_library(tmdfe_meshgen tmdfe::meshgen mesh
  SOURCES gmsh_reader.cpp select.cpp platform.cpp
  PUBLIC tmdfe::mesh)
