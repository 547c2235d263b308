#pragma once
/// \file Cantilever-bar vibration absorber as real FE components: a bar of Timoshenko beam
/// elements clamped at a mounting point (a node of the machine model, a point on a rigid body
/// joined by a rigid link, or the rigid ground), with a rigid tip body (fem::PointMass with
/// inertia and CG offset). Both bending planes, torsion, axial motion and the bar's own mass
/// are in. Also: the study's closed-form sizing (k = 3EI/l³) and its corrections for
/// comparison, the FE frequencies of the bar on a rigid base, length tuning by root finding,
/// and root-stress / tip-deflection output functionals.
///
/// Bar frame (rows of bar_frame()): x along the bar from root to tip, y = the section's local
/// y (width b), z = x × y (depth d). "Plane y" is bending with tip deflection along y
/// (stiffness E·Iz, Iz = d b³/12); "plane z" is deflection along z (E·Iy, Iy = b d³/12).
#include <array>
#include <string>
#include <vector>

#include "common/types.h"
#include "fem/model.h"

namespace tmdfe::absorber {

enum class BarSectionShape { rectangle, round };
enum class TipShape {
  cylinder,  ///< solid cylinder from diameter, length, density
  lumped,    ///< given mass and inertia tensor
};
enum class TipCylinderAxis {
  along_bar,   ///< cylinder axis = bar axis (threaded onto the end)
  across_bar,  ///< cylinder axis = the bar's local y; the bar end touches its curved side
};

/// The rigid body on the bar's free end.
struct TipBody {
  TipShape shape = TipShape::cylinder;
  double diameter = 0.0;  ///< cylinder (m)
  double length = 0.0;    ///< cylinder (m)
  double density = 7850;  ///< cylinder (kg/m³)
  TipCylinderAxis axis = TipCylinderAxis::along_bar;
  double mass = 0.0;             ///< lumped (kg)
  Mat3 inertia = Mat3::Zero();   ///< lumped: about its CG, in the bar frame (kg·m²)
  /// Along the bar axis beyond the bar end (m). Cylinder: gap between the bar end and the
  /// cylinder's surface (the CG then lies a further length/2 (along) or diameter/2 (across)
  /// beyond). Lumped: distance from the bar end to the CG.
  double offset = 0.0;
};

struct BarAbsorberSpec {
  std::string name = "bar";  ///< for messages and parameter names
  /// Node of the base model the root is clamped to; -1 = clamped to the rigid ground.
  /// A node that is itself the slave of a rigid link is replaced by its master.
  Index mount_node = -1;
  /// Root position (m). When it differs from the mount node's position, the root is joined
  /// to the mount node by a rigid link (a point on a rigid body or a bracket).
  Vec3 root = Vec3::Zero();
  Vec3 axis = Vec3::UnitX();           ///< bar direction, root → tip (unit after validation)
  Vec3 y_reference = Vec3::UnitY();    ///< direction of the section's local y (width b)
  BarSectionShape section = BarSectionShape::rectangle;
  double b = 0.006;          ///< width along local y (m), rectangle
  double d = 0.006;          ///< depth along local z (m), rectangle
  double diameter = 0.0;     ///< round section (m)
  double length = 0.1;       ///< free length, root to tip (m)
  fem::Material material{200e9, 0.3, 7850};
  int n_elements = 8;
  TipBody tip;
  double loss_factor = 0.0;  ///< hysteretic η of the bar: K_h += η K_bar
  /// Viscous dashpot (N·s/m) between the tip and the base, acting on the bar's deflection
  /// along local y and z at the tip (the base motion carried rigidly from the root).
  double damper = 0.0;
};

/// Indices of what add_bar_absorber added.
struct BarAbsorberNodes {
  Index root = -1;                 ///< root node (slave of `master`, or fixed to ground)
  Index master = -1;               ///< base node the root is tied to; -1 = ground
  Index tip = -1;
  std::vector<Index> nodes;        ///< root, interior nodes, tip (n_elements + 1)
  Index first_beam = -1;           ///< index into Model::beams; n_elements consecutive
  Index tip_mass = -1;             ///< index into Model::masses
  Index link = -1;                 ///< index into Model::links, or -1 (ground)
  Index damper = -1;               ///< index into Model::springs, or -1 (damper = 0)
};

/// The spec fields a parameter may change (sensitivity, model updating, design).
enum class BarParameter {
  width,        ///< b (m), rectangle
  depth,        ///< d (m), rectangle
  diameter,     ///< D (m), round section
  length,       ///< free length l (m)
  tip_mass,     ///< lumped tip mass (kg); its inertia tensor is held fixed
  tip_length,   ///< tip-cylinder length (m); its mass, inertia and CG offset follow
  loss_factor,  ///< η of the bar
  damper,       ///< tip–base dashpot c (N·s/m)
};
/// Short name of a parameter in design variable names: "b", "d", "diameter", "length", ...
const char* parameter_name(BarParameter k);
/// SI unit of a parameter: "m", "kg", "1" or "N*s/m".
const char* parameter_unit(BarParameter k);
/// Whether the parameter is a field of this spec (width on a round bar or tip_mass on a
/// cylinder tip is not).
bool applies(const BarAbsorberSpec& spec, BarParameter k);
/// The spec's value of the parameter.
double parameter_value(const BarAbsorberSpec& spec, BarParameter k);
/// Writes the parameter's value into the spec (the other fields stay).
void set_parameter(BarAbsorberSpec& spec, BarParameter k, double value);

/// Throws InputError ("bar_absorbers.<name>.<field>: value; expected rule") for a spec that
/// cannot be built: non-positive dimensions, axis and y_reference parallel, too few
/// elements, a mount node outside the model, negative η or damping, a non-positive-definite
/// lumped tip inertia.
void validate(const BarAbsorberSpec& spec, const fem::Model& model);

/// Adds the bar (nodes, beams, rigid tip body, rigid link or ground support, dashpot when
/// damper > 0) to `model`. Validates first. Existing nodes and elements keep their indices.
/// The entries' values are written by regenerate_bar_absorber.
BarAbsorberNodes add_bar_absorber(fem::Model& model, const BarAbsorberSpec& spec);

/// Writes the bar of `spec` into the entries add_bar_absorber made for it (`nodes`): node
/// positions, the beams' orientation, section, material and η, the tip body, the dashpot's
/// location, frame and rate, and the root link's master. The one place a spec becomes model
/// data: add_bar_absorber ends with it, and a parameter change (sensitivity, updating,
/// design) edits the spec and calls it, so nothing reads dimensions back from the elements.
/// The spec must keep the element count and the kind of mount (ground or node) it was built
/// with, and a dashpot only where one was built (damper > 0 then). Does not validate.
void regenerate_bar_absorber(fem::Model& model, BarAbsorberNodes& nodes,
                             const BarAbsorberSpec& spec);

/// Position of bar node i (0 = root, n_elements = tip): root + (l i/n) x̂.
Vec3 bar_node_position(const BarAbsorberSpec& spec, int i);
/// One element of the bar (every element is the same but for its nodes, left at -1).
fem::Beam bar_beam(const BarAbsorberSpec& spec);

/// Rows: bar x, y, z in global coordinates (unit, right-handed).
Mat3 bar_frame(const BarAbsorberSpec& spec);
fem::SectionProperties bar_section(const BarAbsorberSpec& spec);
double bar_mass(const BarAbsorberSpec& spec);  ///< ρ A l (kg)

/// Tip body in global terms: mass, inertia about its CG (global axes), CG − tip node.
struct TipProperties {
  double mass = 0.0;
  Mat3 inertia = Mat3::Zero();
  Vec3 offset = Vec3::Zero();
};
TipProperties tip_properties(const BarAbsorberSpec& spec);

/// The element blocks of one bar, pure functions of the spec (the first element as
/// bar_node_position and bar_beam place it): every beam element of a uniform bar has the same
/// global matrices.
struct BarBlocks {
  Mat12 K_beam, M_beam;  ///< per element (global axes)
  Mat6 M_tip;            ///< rigid tip body at the tip node
  Mat12 C_damper;        ///< dashpot: (tip, root) DOFs
  using Row12 = Eigen::Matrix<double, 12, 1>;
  /// Root bending stress (Pa) per unit DOF of the first element (root, next node):
  /// σ_y = M_z,1 (b/2)/Iz at the +y fibre, σ_z = −M_y,1 (d/2)/Iy at the +z fibre, where M₁ is
  /// the end moment K_e u_e the root exerts on the first element (inertia of that one
  /// element neglected). Static tip force F along +y gives σ_y = −F l (b/2)/Iz.
  Row12 stress_y, stress_z;
  /// Tip deflection relative to the root's rigid motion, along bar y and z (m), on the
  /// (root, tip) DOFs: e·(u_tip − u_root − θ_root × l x̂).
  Row12 tip_y, tip_z;
};
BarBlocks bar_blocks(const BarAbsorberSpec& spec);

/// Static closed form of the root bending stress at tip amplitude δ (m) in plane 1 (y) or 2
/// (z): σ = 3EIδc/(l²I) = 3Eδc/l² (Pa), c the extreme-fibre distance (Euler–Bernoulli, point
/// load at the tip). For comparison with the FE functionals.
double static_root_stress(const BarAbsorberSpec& spec, int plane, double delta);

/// The study's formula and its classical corrections for a bar clamped on a rigid base.
struct BarEstimates {
  double bar_mass = 0.0;     ///< ρ A l (kg)
  double tip_mass = 0.0;     ///< M (kg)
  double k_y = 0.0, k_z = 0.0;  ///< 3EI/l³ for tip deflection along y (E Iz) and z (E Iy), N/m
  double formula_hz_y = 0.0, formula_hz_z = 0.0;    ///< √(k/M)/2π (the study's); ∞ for M = 0
  /// Rayleigh: ω² = 3EI/(l³(M + 33/140 ρAl)) (tip offset and rotary inertia neglected).
  double rayleigh_hz_y = 0.0, rayleigh_hz_z = 0.0;
  /// Torsion: ω² = (GJ/l)/(J_tip,xx + ρ(Iy+Iz) l/3), J_tip about the bar axis through the CG.
  double torsion_hz = 0.0;
  /// Axial: ω² = (EA/l)/(M + ρAl/3).
  double axial_hz = 0.0;
};
BarEstimates bar_estimates(const BarAbsorberSpec& spec);

/// FE frequencies (Hz) of the bar clamped on a rigid base (all modes of the small dense
/// problem, Eigen's generalised self-adjoint solver on M x = μ K x), each mode identified as
/// the one with the largest effective mass (inertia for torsion) for base motion along bar
/// y, z, x and rotation about the bar axis.
struct BarFrequencies {
  double bending_y = 0.0, bending_z = 0.0, torsion = 0.0, axial = 0.0;
};
/// Throws NumericalError when the modal solve fails.
BarFrequencies clamped_bar_frequencies(const BarAbsorberSpec& spec);

/// For a target frequency in one bending plane: the length by the study's formula
/// l = (3EI/(M ω²))^(1/3) and the length at which the FE bar has exactly that frequency.
struct BarTuningReport {
  double target_hz = 0.0;
  int plane = 1;                   ///< 1 = y, 2 = z
  double length_formula = 0.0;     ///< m
  double length_fe = 0.0;          ///< m, FE frequency = target (root find, |Δf|/f < 1e-10)
  BarEstimates estimates;          ///< at length_formula
  BarFrequencies fe_at_formula;    ///< FE frequencies at length_formula
  /// (f_FE(l_formula) − target)/target · 100: how far the formula's bar is off tune.
  double tuning_error_percent = 0.0;
  /// (l_formula − l_FE)/l_FE · 100.
  double length_error_percent = 0.0;
};
/// plane 1 or 2; the spec's length is ignored (its other fields are used). Throws
/// NumericalError when no length in [l_formula/10, 3 l_formula] tunes the bar.
BarTuningReport tune_bar_length(const BarAbsorberSpec& spec, double target_hz, int plane);

}  // namespace tmdfe::absorber
