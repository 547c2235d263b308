#pragma once
/// \file Case (validated structs) → fem::Model: nodes, subdivided members, bodies with
/// their attachment points as rigidly tied nodes, point masses, mounts and supports.
#include <map>
#include <string>
#include <vector>

#include "absorber/bar_absorber.h"
#include "common/error.h"
#include "fem/base_motion.h"
#include "fem/loads.h"
#include "fem/model.h"
#include "study/case/case.h"

namespace tmdfe::study {

/// Where a model node came from in the case file (for error messages about it).
struct NodeOrigin {
  SourceLocation where;
  std::string key_path;  ///< e.g. "nodes.B", "members[2]", "bodies.pump.points.m1"
};

/// An absorber of the case as built into the model.
struct BuiltAbsorber {
  std::string name;
  const AbsorberDef* def = nullptr;  ///< points into the Case (which must outlive this)
  Index attachment = -1;             ///< node the absorber is attached to
  // lumped: per listed direction, the absorber mass node and the spring carrying k, c.
  std::vector<Index> nodes, springs;
  // bar:
  absorber::BarAbsorberSpec spec;
  absorber::BarAbsorberNodes bar;
  std::optional<absorber::BarTuningReport> tuning;  ///< when the length was tuned
};

struct BuiltModel {
  fem::Model model;
  std::vector<NodeOrigin> origins;  ///< per mesh node
  /// Beam element index ranges per case member, [first, last).
  std::vector<std::pair<Index, Index>> member_elements;
  /// Shell element indices per platform and mesh name (model.shells).
  std::map<std::string, std::vector<Index>> shell_regions;
  /// Beam element indices per platform beam or brace ("platform.edge_beam_neg_y",
  /// "platform.brace_1") and per mesh member group ("deck_mesh.frame"), in element order.
  std::map<std::string, std::vector<Index>> beam_regions;
  /// First model node of each platform: the platform's node i is model node first + i.
  std::map<std::string, Index> platform_first_node;
  CaseMeshes meshes;  ///< the platforms as generated (platform frame) and the meshes as read
  std::vector<BuiltAbsorber> absorbers;  ///< lumped ones first, then bars, each in file order
};

/// Generates the case's platforms (mesh::make_platform) and reads its Gmsh files
/// (mesh::read_gmsh), then checks what read_case left for them (check_mesh_references).
/// Throws InputError (the platform's key, the .msh file's line, or the case position).
CaseMeshes mesh_case(const Case& c);

/// Builds the model (meshing it first with mesh_case). Throws InputError for problems only
/// visible once geometry is resolved (e.g. a support on a rigid-body point, a mount between
/// coincident DOFs of one body).
/// Absorbers named in `skip` are left out (an optimisation's baseline).
BuiltModel build_model(const Case& c, const std::vector<std::string>& skip = {});

/// Adds the case's absorbers (except those in `skip`) to the model (build_absorbers.cpp):
/// lumped ones as a point mass on a partially linked node plus a spring, bars through
/// absorber::add_bar_absorber (tuned first when asked). Throws InputError at the absorber.
void add_absorbers(const Case& c, BuiltModel& m, const std::vector<std::string>& skip);

/// The bar spec of a bar absorber (length as given, or 0 when tuned), mounted on `mount`.
absorber::BarAbsorberSpec bar_spec(const Case& c, const AbsorberDef& a, Index mount,
                                   const Vec3& mount_x);

/// Resolves a node reference ("A", "pump", "pump.m1") to a mesh node (throws InputError
/// at the reference when unknown).
Index resolve_node(const BuiltModel& m, const PointRef& ref);

/// The shells a pressure load acts on: all shells of a platform or mesh, or the shells whose
/// nodes all lie in a node set. InputError at the reference when there are none.
std::vector<Index> resolve_shells(const BuiltModel& m, const PointRef& ref);

/// The loads of the named load sets (summed), resolved on the model once: evaluate them at
/// each frequency with fem::HarmonicLoads::at (force loads at ω = 0 for a static analysis).
fem::HarmonicLoads resolve_loads(const Case& c, const std::vector<std::string>& sets,
                                 const BuiltModel& m);

/// Whether any of the load sets holds a base_motion load.
bool has_base_motion(const Case& c, const std::vector<std::string>& sets);

/// The base_motion loads of the named sets resolved on the model and its reduced system `s`
/// (both must outlive the result). InputError at a `supports` entry without a supported DOF.
fem::BaseExcitation resolve_base_motion(const Case& c, const std::vector<std::string>& sets,
                                        const BuiltModel& m, const fem::System& s);

namespace detail {
/// Fills the model from `platforms` and `meshes`, as meshed in out.meshes
/// (build_model_shells.cpp).
void add_platforms_and_meshes(const Case& c, BuiltModel& out);
/// Names the nodes of `nodes: NAME: {nearest: ...}` (aliases of existing nodes).
void add_nearest_nodes(const Case& c, BuiltModel& out);
/// Adds the node sets given by geometry; `structural` = the candidate nodes.
void add_node_selections(const Case& c, BuiltModel& out, const std::vector<Index>& structural);
/// Section properties of a case section (material's ν for the shear areas).
fem::SectionProperties section_properties(const SectionDef& s, double nu);
}  // namespace detail

}  // namespace tmdfe::study
