#pragma once
/// \file The case file (format v1) as plain, validated structs in SI units. Produced by
/// study::read_case; every name reference in here has been checked to exist.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/types.h"
#include "mesh/gmsh_reader.h"
#include "mesh/platform.h"

namespace tmdfe::study {

struct MaterialDef {
  SourceLocation where;
  double E = 0, nu = 0, rho = 0;
  double loss_factor = 0;  ///< structural (hysteretic) loss factor η ≥ 0 of beams of this material
};

/// Rayleigh damping C = α M + β K (α in 1/s, β in s), globally or per member.
struct RayleighDef {
  double alpha = 0, beta = 0;
};

enum class SectionShape { rectangle, circle, tube, rect_hollow, i_section, general };

/// Dimensions used depend on the shape: rectangle b h; circle d; tube d t; rect_hollow b h t;
/// i_section b h tw tf; general A Iy Iz J (+ optional Asy Asz, 0 = no shear deformation).
struct SectionDef {
  SourceLocation where;
  SectionShape shape = SectionShape::rectangle;
  double b = 0, h = 0, d = 0, t = 0, tw = 0, tf = 0;
  double A = 0, Iy = 0, Iz = 0, J = 0, Asy = 0, Asz = 0;
  /// Optional depth (m) of a general section: only used (and then required) where the
  /// section's depth matters, i.e. for the eccentricity of platform beams. 0 = not given.
  double depth = 0;
};

/// A shell section (`shell_sections`): thickness and material of flat shell elements.
struct ShellSectionDef {
  SourceLocation where;
  double thickness = 0;  ///< m, > 0
  std::string material;
  /// Mid-surface offset along the element normal from the nodes' plane (m); adds to the
  /// offset a platform's node_plane implies.
  double offset = 0;
  std::optional<RayleighDef> rayleigh;  ///< element Rayleigh damping (adds to the global one)
};

/// A point reference as written in the case: "A" (a node), "pump" (a body's reference node,
/// at its centre of gravity) or "pump.m1" (a body attachment point). Resolved by build_model;
/// read_case has already checked it names something that exists.
struct PointRef {
  SourceLocation where;
  std::string name;
};

struct NodeDef {
  SourceLocation where;
  Vec3 x = Vec3::Zero();
};

struct MemberDef {
  SourceLocation where;
  std::string name;  ///< optional label ("" → "members[i]")
  PointRef from, to;
  std::string section, material;
  int elements = 1;                    ///< subdivision, ≥ 1
  Vec3 up = Vec3(0, 0, 1);             ///< section z (height) direction; not parallel to member
  bool up_given = false;
  std::optional<RayleighDef> rayleigh;  ///< per-member Rayleigh damping (adds to the global one)
};

/// Node selection by geometry for `node_sets` (evaluated by build_model over the structure's
/// nodes: case nodes, member, platform and mesh nodes; body points excluded). An empty
/// selection is an InputError at `where`.
struct NodeSelectionDef {
  SourceLocation where;
  std::string key_path;  ///< "node_sets.NAME"
  enum class Kind { box, plane } kind = Kind::box;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  ///< box corners (m), min <= max
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitZ();  ///< plane through point, normal (≠ 0)
  double tolerance = 1e-6;  ///< m, >= 0
};

/// `nodes: NAME: {nearest: [x, y, z], max_distance: m}`: a second name (alias) for the
/// existing structural node (case node, platform or mesh node) nearest to `point`.
struct NearestNodeDef {
  SourceLocation where;
  Vec3 point = Vec3::Zero();
  std::optional<double> max_distance;  ///< m; unset = any distance
};

/// A generated cantilevered platform (`platforms`, mesh::make_platform). `params` is in the
/// platform frame (the global frame translated by `origin`, the root-edge centre); beam
/// depths are already filled in from the sections.
struct PlatformDef {
  SourceLocation where;
  Vec3 origin = Vec3::Zero();
  std::string shell;  ///< shell section of the deck (its thickness is params.thickness)
  mesh::PlatformParams params;
  /// Platform beam and brace member name ("edge_beam_neg_y", a stiffener, ...) → section,
  /// material.
  std::map<std::string, std::pair<std::string, std::string>> beam_sections;
  /// Generated once by read_case (platform frame); build_model translates it by origin.
  std::shared_ptr<const mesh::Platform> generated;
  /// `root: free`: the root nodes are not clamped (the platform hangs on members the case
  /// adds, e.g. columns); the node set P.root still names them.
  bool clamp_root = true;
};

/// A Gmsh mesh (`meshes`): physical groups turned into shells and beams.
struct MeshDef {
  SourceLocation where;
  std::string file;  ///< path as resolved (relative to the case file's folder)
  struct Shells {
    SourceLocation where;
    std::string group, section;  ///< physical surface group, shell section
  };
  struct Members {
    SourceLocation where;
    std::string group, section, material;  ///< physical curve group, beam section, material
    Vec3 up = Vec3::UnitZ();               ///< section z direction (not parallel to any line)
    Vec3 offset = Vec3::Zero();            ///< m, node → beam centroid (global), both ends
  };
  std::vector<Shells> shells;
  std::vector<Members> members;
  std::shared_ptr<const mesh::GmshMesh> gmsh;  ///< read once by read_case
};

/// DOF mask ux uy uz rx ry rz.
using DofMask = std::array<bool, 6>;

struct SupportDef {
  SourceLocation where;
  std::vector<PointRef> nodes;  ///< node names, or node-set names (expanded by build_model)
  DofMask fix{};                ///< "all" → all true; or a list like [ux, uy, rz]
};

struct BodyDef {
  SourceLocation where;
  double mass = 0;
  Vec3 cg = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  ///< about the CG, global axes; symmetric positive semi-definite
  std::vector<std::pair<std::string, Vec3>> points;  ///< attachment points, in given order
  /// Optional spinning rotor inside the body (gyroscopic coupling; off unless an analysis
  /// sets a spin speed): polar inertia (kg·m²) about the unit spin axis through the CG.
  struct Rotor {
    double polar_inertia = 0;
    Vec3 axis = Vec3::UnitZ();
  };
  std::optional<Rotor> rotor;
};

struct PointMassDef {
  SourceLocation where;
  PointRef node;
  double mass = 0;
  Mat3 inertia = Mat3::Zero();
  Vec3 offset = Vec3::Zero();  ///< CG − node position
};

struct MountDef {
  SourceLocation where;
  PointRef a;
  std::optional<PointRef> b;  ///< empty → to ground
  Vec6 k = Vec6::Zero();      ///< kx ky kz (N/m) krx kry krz (N·m/rad), local frame
  Vec6 c = Vec6::Zero();      ///< viscous dampings, same layout (N·s/m, N·m·s/rad)
  Mat3 frame = Mat3::Identity();  ///< rows = local x, y, z in global axes (orthonormal)
  std::optional<Vec3> location;   ///< spring point; default: point a
  double loss_factor = 0;         ///< hysteretic loss factor η ≥ 0 of the mount
};

/// One harmonic load, applied at a point (node, body or body point). All phasors are
/// Re{F e^{iωt}} with phase in degrees.
struct LoadDef {
  SourceLocation where;
  enum class Kind { force, unbalance, spectrum, pressure } kind = Kind::force;
  PointRef at;  ///< unused by pressure loads
  // pressure: uniform pressure (Pa, along each shell's normal) on the shells of `on` (a
  // platform or mesh name: all its shells; or a node set: the shells with all nodes in it);
  // harmonic phase in `phase_deg`.
  PointRef on;
  double pressure = 0;
  // force: force (N) and moment (N·m) amplitudes per global component, with phases.
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  Vec3 force_phase_deg = Vec3::Zero(), moment_phase_deg = Vec3::Zero();
  // unbalance: rotating force m·e·Ω² in the plane normal to `axis`, Ω = the excitation
  // frequency (synchronous); `phase_deg` of the force's first in-plane component.
  double mass_eccentricity = 0;  ///< m·e (kg·m)
  Vec3 axis = Vec3::UnitZ();
  double phase_deg = 0;
  // spectrum: a table of frequency (Hz) vs complex force components, e.g. from force
  // identification. Columns: f, Fx_re, Fx_im, Fy_re, Fy_im, Fz_re, Fz_im (moments optional).
  std::string file;  ///< CSV path, resolved relative to the case file's folder
  std::vector<double> table_hz;
  std::vector<std::array<Complex, 6>> table_values;  ///< per row: Fx Fy Fz Mx My Mz
};

/// A response output of a harmonic analysis: a point's motion in global directions.
struct OutputDef {
  SourceLocation where;
  PointRef at;
  std::vector<int> directions;  ///< 0..5 = x y z rx ry rz
  enum class Quantity { displacement, velocity, acceleration } quantity = Quantity::displacement;
};

struct HarmonicAnalysisDef {
  std::vector<std::string> loads;  ///< names of load sets (Case::loads), summed
  double f_min_hz = 0, f_max_hz = 0;
  int points = 200;
  bool log_spacing = false;
  int resonance_points = 0;          ///< extra points clustered at each resonance in the band
  std::vector<double> extra_hz;      ///< frequencies always included (e.g. the running speed)
  enum class Method { automatic, direct, modal } method = Method::automatic;
  int modes = 0;                     ///< modes kept by the modal method (0 = automatic)
  double modal_damping = 0;          ///< modal damping ratio ζ added to every kept mode (modal only)
  std::optional<double> spin_hz;     ///< rotor speed; absent = no gyroscopic coupling
  std::vector<OutputDef> outputs;
  std::optional<std::array<double, 2>> rms_band_hz;  ///< band for RMS values of each output
  std::vector<double> ods_hz;        ///< frequencies for operating-deflection-shape .vtu
};

/// Linear static analysis K u = f: the force loads of the named sets (phases must be 0),
/// plus optional gravity acting on every mass of the model (self-weight of beams and shells
/// included).
struct StaticAnalysisDef {
  std::vector<std::string> loads;  ///< load set names (type: force or pressure only)
  std::optional<Vec3> gravity;     ///< acceleration of gravity (m/s²), e.g. [0, 0, -9.81]
  std::vector<OutputDef> outputs;  ///< displacements reported in results.json (optional)
};

/// One measured (or simulated) channel: a CSV column seen as a point's motion in one global
/// direction. Samples in the file times `scale` are SI (m, m/s, m/s²).
struct SensorDef {
  SourceLocation where;
  std::string column;  ///< CSV header name
  PointRef at;
  int direction = 0;  ///< 0..5 = x y z rx ry rz
  OutputDef::Quantity quantity = OutputDef::Quantity::acceleration;
  double scale = 1.0;  ///< file units → SI, e.g. 9.80665 for g, 1e-3 for mm/s
};

/// `measurements.NAME`: a time-history CSV and its channels. The file is read (and fully
/// validated) by read_case when an identify or evaluate analysis uses the measurement; a
/// simulate analysis writes it instead.
struct MeasurementDef {
  SourceLocation where;
  std::string file;  ///< path as resolved: relative to the case file's folder
  std::string file_as_given;
  std::string time_column;   ///< empty: sample_rate is used
  double sample_rate = 0;    ///< Hz (without a time column)
  std::vector<SensorDef> channels;
  /// The samples (SI, columns in `channels` order), filled by read_case for measurements
  /// that an identify or evaluate analysis reads.
  struct Record {
    double sample_rate = 0;
    double start_time = 0;
    std::vector<std::string> names;
    Matrix samples;
  };
  std::optional<Record> record;
};

/// `type: identify`: forces at a point recovered from a measurement (inverse/identification.h).
struct IdentifyAnalysisDef {
  std::string measurement;
  PointRef at;                  ///< the point the identified loads act on
  std::vector<int> directions;  ///< identified load components 0..5 = Fx Fy Fz Mx My Mz
  double f_min_hz = 0, f_max_hz = 0;  ///< the band of FFT lines identified
  SourceLocation band_where;          ///< of band_hz (checked against the record later)
  std::string method = "gcv";   ///< gcv | l_curve | none | fixed
  double lambda = 0;            ///< for method fixed
  std::vector<double> noise;    ///< per-channel noise σ (SI) for whitening weights; empty: 1
  double tone_threshold = 0;    ///< N: dominant tones at least this large ...
  double tone_relative_threshold = 0.1;  ///< ... and this fraction of the largest line
};

/// `type: evaluate`: before/after measurements as the study evaluates them.
struct EvaluateAnalysisDef {
  std::string before, after;  ///< measurement names (same channel declarations)
  double f_low_hz = 25, f_high_hz = 55;
  int order = 3;
  bool zero_phase = false;
  double running_hz = 47;
  double skip_s = 0;           ///< filter start-up left out of the band RMS
  int segment_length = 4096;   ///< Welch segments of the spectra CSV
  SourceLocation after_where;  ///< of `after` (checked against the records later)
};

/// `type: simulate`: a seeded record of the model's response to tones (load sets at a
/// frequency), band-limited random forces and sensor noise, written as a measurement's CSV.
struct SimulateAnalysisDef {
  std::string measurement;  ///< its channels and file; needs sample_rate, no time column
  double duration = 0;      ///< s
  struct ToneDef {
    std::vector<std::string> loads;  ///< load sets evaluated at frequency_hz
    double frequency_hz = 0;
  };
  std::vector<ToneDef> tones;
  struct RandomDef {
    PointRef at;
    double f_low_hz = 0, f_high_hz = 0;
    Vec3 psd = Vec3::Zero();  ///< N²/Hz per global force direction x, y, z
  };
  std::vector<RandomDef> random;
  std::vector<double> noise;  ///< per channel RMS (SI units of its quantity), or one for all
  std::uint64_t seed = 1;
};

/// A vibration absorber attached to the model (`absorbers:`), built into it by build_model
/// so that every analysis includes it.
struct AbsorberDef {
  SourceLocation where;
  std::string name;
  enum class Kind { lumped, bar } kind = Kind::lumped;
  PointRef at;  ///< attachment point (lumped) or mounting point (bar)

  // lumped: a point mass joined to `at` by a spring k and a dashpot c per listed direction.
  // form shared: one mass moving along every listed direction (the study's two-mass model,
  // Eq. 36); per_direction: one 1-DOF absorber of `mass` per direction, each riding with the
  // attachment point (partial rigid link) in the other DOFs.
  enum class Form { shared, per_direction } form = Form::shared;
  double mass = 0;              ///< kg (per absorber mass)
  std::vector<int> directions;  ///< 0..2 = global x y z
  std::vector<double> k, c;     ///< per listed direction, N/m and N·s/m

  // bar: a cantilever bar of Timoshenko beams with a rigid tip body (absorber/bar_absorber.h).
  bool round = false;
  double b = 0, d = 0, diameter = 0;  ///< section (m): b along y_reference, d normal to it
  double length = 0;                  ///< free length (m); 0 when tuned
  std::optional<double> tune_hz;      ///< length chosen so the FE bar has this frequency
  bool tune_by_formula = false;       ///< tune with l = (3EI/(Mω²))^(1/3) instead of the FE bar
  int tune_plane = 1;                 ///< 1: tip motion along y_reference, 2: normal to it
  std::string material;
  Vec3 axis = Vec3::UnitX();          ///< root → tip (unit)
  Vec3 y_reference = Vec3::UnitY();   ///< section width direction (not parallel to axis)
  std::optional<Vec3> root;           ///< root position (default: the point's position)
  int elements = 8;
  bool tip_cylinder = false;          ///< tip as cylinder {diameter, length, density}
  bool tip_across = false;            ///< cylinder axis across the bar (along y_reference)
  double tip_mass = 0, tip_diameter = 0, tip_length = 0, tip_density = 7850, tip_offset = 0;
  Mat3 tip_inertia = Mat3::Zero();    ///< lumped tip: about its CG, bar frame (kg·m²)
  double loss_factor = -1;            ///< bar η; < 0: the material's
  double damper = 0;                  ///< tip–base dashpot (N·s/m)
  double operating_amplitude = 0;     ///< tip amplitude (m) for the root-stress report; 0: none
};

/// One design variable of an optimise analysis: `absorber.parameter` with bounds.
struct DesignVariableDef {
  SourceLocation where;
  std::string absorber;
  std::string parameter;  ///< lumped: k_x, c_y, ...; bar: width depth diameter length
                          ///< tip_mass tip_length loss_factor damper
  int direction = -1;     ///< lumped: 0..2
  bool stiffness = true;  ///< lumped: k (true) or c
  double lower = 0, upper = 0;
};

/// `type: optimise`: absorber parameters minimising a response functional.
struct OptimiseAnalysisDef {
  std::vector<std::string> loads;      ///< load sets (force, unbalance ∝ Ω², spectrum)
  std::vector<double> frequencies_hz;  ///< tones or a band grid
  std::vector<OutputDef> outputs;      ///< displacement outputs
  std::vector<double> output_weights;  ///< per output entry (weight of each of its directions)
  enum class Objective { rms, peak, h2 } objective = Objective::rms;
  std::vector<DesignVariableDef> variables;
  enum class Method { ipopt, nelder_mead, both } method = Method::ipopt;
  // constraints (bars): length ≤ space, section ≥ minimum, root stress ≤ allowable / SF,
  // tip amplitude ≤ clearance, total added mass ≤ budget.
  std::map<std::string, double> space;  ///< per bar absorber name (m)
  double min_section = 0;
  double allowable_stress = 0, safety_factor = 1;  ///< Pa; 0 = no stress constraint
  double tip_clearance = 0;                        ///< m; 0 = none
  std::optional<double> mass_budget;               ///< kg
  int max_iterations = 500;
  /// Bar sizing of the lumped optimum (the study's Table 6): section, material, tip mass.
  struct BarSizing {
    double b = 0, d = 0;
    std::string material;
    double tip_mass = 0;
  };
  std::optional<BarSizing> size_bars;
  /// `reduction`: the design loop on a Craig–Bampton reduction of the structure (its nodes
  /// with no mount, absorber, load, output or body attached are the interior), then a final
  /// check on the full model (study/optimise_reduction.h).
  struct Reduction {
    SourceLocation where;
    std::string key_path;  ///< "analyses[i].reduction"
    double cutoff_hz = 0;  ///< > 0: every fixed-interface mode up to it
    int modes = 0;         ///< else: the lowest n fixed-interface modes
    /// Band (Hz) of the reduced-vs-full FRF check; unset: the design frequencies' span
    /// ([0.8 f, 1.2 f] around a single tone).
    std::optional<std::array<double, 2>> band_hz;
  };
  std::optional<Reduction> reduction;
  /// `placement`: candidate mounting points (points of the body it is mounted on) per bar.
  struct Placement {
    SourceLocation where;
    std::string absorber;
    std::vector<PointRef> candidates;
  };
  std::vector<Placement> placement;
  /// rank: each bar at its candidate with the largest baseline response along the bar's
  /// working direction; enumerate: every combination designed, the best objective kept.
  enum class PlacementRule { rank, enumerate } placement_rule = PlacementRule::rank;
  /// Also design on the rigid-frame model (every structure DOF held) and compare.
  bool compare_rigid = false;
};

/// One model parameter of a sensitivity or update analysis (study/parameters.h resolves it
/// to a fem::ModelParameter). Exactly one target key is given:
///   region: a platform or mesh ("platform" = all of it), a platform part ("platform.deck",
///           "platform.edge_beams", a stiffener, cross beam or brace name) or a case member
///           name → property E | rho (its elements), thickness (its shells);
///   section: a section name → b | h | d | t | tw | tf (every beam of that section);
///   mounts: "all" or a mount index → k_x k_y k_z k_rx k_ry k_rz (the local rates);
///   body: a body name → mass | Ixx | Iyy | Izz;
///   absorber: a bar absorber name → width | depth | diameter | length | tip_mass.
struct ParameterDef {
  SourceLocation where;
  std::string key_path;  ///< e.g. "analyses[2].parameters[0]"
  enum class Target { region, section, mounts, body, absorber } target = Target::region;
  std::string name;      ///< the region, section, body or absorber; mounts: "all" or an index
  std::string property;  ///< as listed above
  std::optional<double> lower, upper;  ///< bounds (update analyses; SI)
};

/// `type: sensitivity`: ∂f/∂p of the lowest modes for each parameter, normalised (p/f)(∂f/∂p).
struct SensitivityAnalysisDef {
  int modes = 10;
  std::vector<ParameterDef> parameters;
  double cluster_tolerance = 1e-4;  ///< relative gap under which eigenvalues count as repeated
};

/// `type: update`: parameters fitted (Ipopt least squares) so the model's modes match
/// measured frequencies, paired by a mode's dominant direction and/or by MAC with measured
/// shapes at sensor points.
struct UpdateAnalysisDef {
  int modes = 20;  ///< modes computed per iteration (the pool targets are paired within)
  std::vector<ParameterDef> parameters;  ///< each with lower and upper
  struct Target {
    SourceLocation where;
    double frequency_hz = 0;
    int direction = -1;  ///< 0..2: the n-th mode (n = order) whose dominant effective mass is along it
    int order = 1;
    /// Optional measured shape: values at points/directions (any scale), paired by MAC.
    std::vector<std::pair<PointRef, int>> shape_points;
    std::vector<double> shape_values;
    double weight = 1;
  };
  std::vector<Target> targets;
  double tolerance_percent = 1;  ///< reported: every |error| below it counts as matched
  int max_iterations = 100;
  /// Smallest MAC for pairing with a measured shape and for tracking a mode between iterates.
  double min_mac = 0.6;
};

enum class AnalysisType { modal, harmonic, static_, identify, evaluate, simulate, optimise,
                          sensitivity, update };

struct ModalAnalysisDef {
  int modes = 10;                 ///< lowest n (when no band)
  std::optional<std::array<double, 2>> band_hz;  ///< all modes in [f1, f2] Hz
  std::optional<double> shift_hz;  ///< optional shift (Hz) for the lowest-n search
  bool allow_rigid_modes = false;  ///< true for free or partly free structures
};

struct AnalysisDef {
  SourceLocation where;
  AnalysisType type = AnalysisType::modal;
  std::string name;  ///< unique; default "<type>", "<type>_2", ... (used for output names)
  ModalAnalysisDef modal;
  HarmonicAnalysisDef harmonic;
  StaticAnalysisDef static_;
  IdentifyAnalysisDef identify;
  EvaluateAnalysisDef evaluate;
  SimulateAnalysisDef simulate;
  OptimiseAnalysisDef optimise;
  SensitivityAnalysisDef sensitivity;
  UpdateAnalysisDef update;
};

struct Case {
  std::string file;  ///< path as given
  std::string title;
  std::map<std::string, MaterialDef> materials;
  std::map<std::string, SectionDef> sections;
  std::map<std::string, ShellSectionDef> shell_sections;
  std::vector<std::pair<std::string, PlatformDef>> platforms;  ///< in file order
  std::vector<std::pair<std::string, MeshDef>> meshes;         ///< in file order
  std::vector<std::pair<std::string, NodeDef>> nodes;  ///< in file order
  std::vector<std::pair<std::string, NearestNodeDef>> nearest_nodes;  ///< aliases, file order
  std::vector<MemberDef> members;
  std::map<std::string, std::vector<PointRef>> node_sets;
  std::map<std::string, NodeSelectionDef> node_selections;  ///< node sets given by geometry
  std::vector<SupportDef> supports;
  std::vector<std::pair<std::string, BodyDef>> bodies;  ///< in file order
  std::vector<PointMassDef> point_masses;
  std::vector<MountDef> mounts;
  RayleighDef rayleigh;  ///< global Rayleigh damping (`damping: {rayleigh: {...}}`)
  std::map<std::string, std::vector<LoadDef>> loads;  ///< named load sets
  std::vector<AbsorberDef> absorbers;  ///< in file order
  std::vector<AnalysisDef> analyses;
  std::map<std::string, MeasurementDef> measurements;  ///< `measurements:` by name
};

/// Reads and validates a case file. Throws InputError ("file:line:col: key.path: ...") on
/// the first problem: YAML syntax, unknown key, wrong type, missing key, out-of-range value,
/// reference to an unknown name.
Case read_case(const std::string& path);

}  // namespace tmdfe::study
