#pragma once
/// \file The ParaView files of the modal, harmonic and static runs (docs/results.md): one
/// .vtu with every shape as a named array, and for modes and operating deflection shapes a
/// .pvd collection of one .vtu per mode / frequency (timestep: the mode number / the
/// frequency in Hz) with the same array names in each, so that ParaView animates them.
#include <string>
#include <vector>

#include "common/atomic_output.h"
#include "mesh/vtu_writer.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study::detail {

/// Geometry for ParaView: beams and rigid links as lines, springs as lines (or a vertex
/// for springs to ground), masses as vertices, shells as their cells. cell_data "kind":
/// 0 beam, 1 rigid link, 2 spring, 3 mass, 4 shell.
mesh::VtuData model_geometry(const fem::Model& model);

/// The names written (relative to the output folder) by each writer, the .pvd first.
struct VtuFiles {
  std::string vtu;                ///< NAME.vtu (static) / NAME.vtu / NAME_ods.vtu
  std::string pvd;                ///< NAME.pvd / NAME_ods.pvd; empty for static
  std::string folder;             ///< NAME_mode_shapes/ / NAME_ods/ holding the series' .vtu files
  std::vector<std::string> all;   ///< every file (the series' files under folder/)
};

/// NAME.vtu (arrays "mode NN (f Hz) displacement" / "... rotation"), NAME.pvd and
/// NAME_mode_shapes/mode_NN.vtu (arrays "displacement", "rotation"; timestep NN).
VtuFiles write_mode_shape_files(AtomicOutput& out, const fem::Model& model, const ModalRun& run,
                                const mesh::VtuOptions& options);

/// NAME_ods.vtu (arrays "ODS f Hz real displacement" / "... imag displacement"), NAME_ods.pvd
/// and NAME_ods/ods_NN.vtu (arrays "real displacement", "imag displacement"; timestep f).
VtuFiles write_ods_files(AtomicOutput& out, const fem::Model& model, const HarmonicRun& run,
                         const mesh::VtuOptions& options);

/// NAME.vtu with point data "displacement" and "rotation".
VtuFiles write_static_files(AtomicOutput& out, const fem::Model& model, const StaticRun& run,
                            const mesh::VtuOptions& options);

}  // namespace tmdfe::study::detail
