/// \file The key tables of the case format (case_keys.h says how to add a key). Key order is
/// the order of the "allowed keys" error messages. Descriptions and units follow
/// docs/case-format.md.
///
/// Fallbacks: a key whose value form is `any` is described (name, unit, description) but its
/// value is checked by the reader only (the scalar keys of identify / evaluate / simulate);
/// the mappings inside platforms and meshes (edge_beams, stiffeners, cross_beams, braces,
/// root, mesh shells and members) keep their key lists in read_case_shells.cpp for now, and
/// the schema leaves their content open.
#include "study/case/case_keys.h"

#include <map>

#include "common/error.h"

namespace tmdfe::study::keys {

namespace {

const std::vector<std::string_view> kDirections = {"x", "y", "z", "rx", "ry", "rz"};

/// The first two keys of every analysis table.
Key type(std::string_view t) { return {"type", "word", "", "analysis type", req, {t}}; }
const Key kName{"name", "text", "", "analysis name (default: its type)"};

// The tables are data, laid out one key per line by hand.
// clang-format off
std::vector<Table> top_level() {
  return {
      {"case", "A tmdfe case file (docs/case-format.md), format version 1.",
       {
           {"format", "integer", "", "case format version; must be 1"},
           {"title", "text | null", "", "a line of text naming the case"},
           {"materials", "name->{material}", "", "materials by name"},
           {"sections", "name->{section}", "", "beam cross-sections by name"},
           {"shell_sections", "name->{shell_section}", "", "shell sections by name"},
           {"platforms", "name->{platform}", "", "generated cantilevered platforms by name"},
           {"meshes", "name->{mesh}", "", "Gmsh meshes by name"},
           {"nodes", "name->(vec3 | {nearest_node})", "m", "nodes by name: [x, y, z]"},
           {"bodies", "name->{body}", "", "rigid bodies (machines) by name"},
           {"node_sets", "name->([text] | {node_selection})", "",
            "named sets of points, or a box / plane selection"},
           {"members", "[{member}]", "", "beam members"},
           {"supports", "[{support}]", "", "supported (fixed) degrees of freedom"},
           {"point_masses", "[{point_mass}]", "", "point masses on nodes"},
           {"mounts", "[{mount}]", "", "mounts (spring-dashpots) between two points"},
           {"damping", "{damping}?", "", "global damping"},
           {"absorbers", "name->{absorber}", "", "vibration absorbers by name"},
           {"loads", "name->[{load}]", "", "load sets by name"},
           {"measurements", "name->{measurement}", "", "measured time histories by name"},
           {"analyses", "[{analysis}]", "", "the analyses to run, in order", req},
           {"include", "[text] | text", "", "case files whose definitions merge into this one"},
       }},
  };
}

std::vector<Table> definitions() {
  return {
      {"material", "A linear elastic isotropic material.",
       {
           {"E", "number", "Pa", "Young's modulus", req},
           {"nu", "number", "", "Poisson's ratio, -1 < nu < 0.5", req},
           {"rho", "number", "kg/m^3", "density", req},
           {"loss_factor", "number", "", "hysteretic loss factor eta (default 0)"},
       }},
      {"section.rectangle", "Solid rectangle b x h.",
       {{"shape", "word", "", "section shape", req, {"rectangle"}},
        {"b", "number", "m", "width (local y)", req},
        {"h", "number", "m", "height (local z)", req}},
       "shape"},
      {"section.circle", "Solid circle.",
       {{"shape", "word", "", "section shape", req, {"circle"}},
        {"d", "number", "m", "diameter", req}},
       "shape"},
      {"section.tube", "Circular tube.",
       {{"shape", "word", "", "section shape", req, {"tube"}},
        {"d", "number", "m", "outer diameter", req},
        {"t", "number", "m", "wall thickness, t < d/2", req}},
       "shape"},
      {"section.rect_hollow", "Hollow rectangle.",
       {{"shape", "word", "", "section shape", req, {"rect_hollow"}},
        {"b", "number", "m", "outer width", req},
        {"h", "number", "m", "outer height", req},
        {"t", "number", "m", "wall thickness", req}},
       "shape"},
      {"section.i_section", "I section (web along local z).",
       {{"shape", "word", "", "section shape", req, {"i_section"}},
        {"b", "number", "m", "flange width", req},
        {"h", "number", "m", "overall height", req},
        {"tw", "number", "m", "web thickness", req},
        {"tf", "number", "m", "flange thickness", req}},
       "shape"},
      {"section.general", "A section given by its properties.",
       {{"shape", "word", "", "section shape", req, {"general"}},
        {"A", "number", "m^2", "area", req},
        {"Iy", "number", "m^4", "second moment about local y", req},
        {"Iz", "number", "m^4", "second moment about local z", req},
        {"J", "number", "m^4", "torsion constant", req},
        {"Asy", "number", "m^2", "shear area along local y (0: no shear deformation)"},
        {"Asz", "number", "m^2", "shear area along local z"},
        {"depth", "number", "m", "section depth (for stresses)"}},
       "shape"},
  };
}

std::vector<Table> bodies_and_damping() {
  return {
      {"shell_section", "A shell section: thickness and material.",
       {
           {"thickness", "number", "m", "shell thickness", req},
           {"material", "text", "", "a material name", req},
           {"offset", "number", "m", "mid-surface offset along the normal (default 0)"},
           {"rayleigh", "{rayleigh}", "", "element Rayleigh damping"},
       }},
      {"nearest_node", "A name for the existing node nearest to a point.",
       {
           {"nearest", "vec3", "m", "the point [x, y, z]", req},
           {"max_distance", "number", "m", "largest accepted distance to the node"},
       }},
      {"body", "A rigid body (machine): mass, centre of gravity, inertia, attachment points.",
       {
           {"mass", "number", "kg", "mass", req},
           {"cg", "vec3", "m", "centre of gravity [x, y, z]", req},
           {"inertia", "[number] | [[number]]", "kg*m^2",
            "about the CG: [Ixx, Iyy, Izz] or a symmetric 3x3 tensor", req},
           {"points", "name->vec3", "m", "attachment points by name: [x, y, z]"},
           {"rotor", "{rotor}", "", "a rotor spinning inside the body (gyroscopics)"},
       }},
      {"rotor", "A rotor: polar inertia and spin axis.",
       {
           {"polar_inertia", "number", "kg*m^2", "polar moment of inertia", req},
           {"axis", "vec3", "", "spin axis [x, y, z]", req},
       }},
      {"rayleigh", "Rayleigh damping C = alpha M + beta K.",
       {
           {"alpha", "number", "1/s", "mass-proportional coefficient"},
           {"beta", "number", "s", "stiffness-proportional coefficient"},
       }},
      {"damping", "Global damping.",
       {{"rayleigh", "{rayleigh}", "", "Rayleigh damping of the whole model"}}},
  };
}

std::vector<Table> links() {
  return {
      {"node_selection", "Nodes selected by a box or a plane (exactly one of them).",
       {{"box", "{box}", "", "nodes inside a box"},
        {"plane", "{plane}", "", "nodes on a plane"}}},
      {"box", "An axis-aligned box.",
       {{"min", "vec3", "m", "lower corner", req},
        {"max", "vec3", "m", "upper corner", req},
        {"tolerance", "number", "m", "distance tolerance"}}},
      {"plane", "A plane through a point.",
       {{"point", "vec3", "m", "a point of the plane", req},
        {"normal", "vec3", "", "the plane normal", req},
        {"tolerance", "number", "m", "distance tolerance"}}},
      {"member", "A beam member from one point to another, split into elements.",
       {
           {"from", "text", "", "start POINT", req},
           {"to", "text", "", "end POINT", req},
           {"section", "text", "", "a section name", req},
           {"material", "text", "", "a material name", req},
           {"elements", "integer", "", "number of elements (default 1)"},
           {"up", "vec3", "", "a vector in the local x-z plane (default [0, 0, 1])"},
           {"name", "text", "", "member name (sensitivities, results)"},
           {"rayleigh", "{rayleigh}", "", "element Rayleigh damping"},
       }},
      {"support", "Fixed degrees of freedom of some points.",
       {{"nodes", "[text]", "", "POINTs or node sets", req},
        {"fix", "word | [word]", "", "all, or a list of DOFs", req,
         {"all", "ux", "uy", "uz", "rx", "ry", "rz"}}}},
      {"point_mass", "A point mass on a node.",
       {{"node", "text", "", "the POINT carrying it", req},
        {"mass", "number", "kg", "mass", req},
        {"inertia", "[number] | [[number]]", "kg*m^2", "rotary inertia about its CG"},
        {"offset", "vec3", "m", "CG offset from the node"}}},
      {"mount", "A mount (spring-dashpot) between two points or a point and ground.",
       {
           {"between", "[text]", "", "[POINT, POINT] or [POINT, ground]", req},
           {"k", "[number]", "N/m", "stiffnesses [kx, ky, kz(, krx, kry, krz)] (N/m, N*m/rad)",
            req},
           {"c", "[number]", "N*s/m", "viscous damping per direction"},
           {"loss_factor", "number", "", "hysteretic loss factor"},
           {"frame", "{frame}", "", "the mount's local axes"},
           {"location", "vec3", "m", "where the mount acts [x, y, z]"},
       }},
      {"frame", "Local axes.",
       {{"x", "vec3", "", "local x axis", req}, {"z", "vec3", "", "local z axis", req}}},
  };
}

std::vector<Table> absorbers() {
  return {
      {"absorber.lumped", "A lumped (mass-spring-dashpot) absorber.",
       {
           {"type", "word", "", "absorber type", req, {"lumped"}},
           {"at", "text", "", "the POINT it is fixed to", req},
           {"mass", "number", "kg", "absorber mass", req},
           {"directions", "[word]", "", "directions it acts in", req, {"x", "y", "z"}},
           {"k", "[number]", "N/m", "stiffness per direction", req},
           {"c", "[number]", "N*s/m", "damping per direction"},
           {"form", "word", "", "one mass for all directions, or one per direction", opt,
            {"shared", "per_direction"}},
       },
       "type"},
      {"absorber.bar", "A cantilever-bar absorber (FE beam with a tip body).",
       {
           {"type", "word", "", "absorber type", req, {"bar"}},
           {"at", "text", "", "the POINT it is fixed to", req},
           {"root", "vec3", "m", "root position [x, y, z]"},
           {"axis", "vec3", "", "bar axis, root to tip", req},
           {"y_reference", "vec3", "", "direction of the section's local y", req},
           {"section", "{bar_section}", "", "bar section", req},
           {"length", "number", "m", "free length (or tune)"},
           {"tune", "{tuning}", "", "length chosen to tune a frequency (or length)"},
           {"material", "text", "", "a material name", req},
           {"elements", "integer", "", "number of beam elements (default 8)"},
           {"tip", "{tip}", "", "tip body", req},
           {"loss_factor", "number", "", "bar loss factor"},
           {"damper", "number | {damper}", "N*s/m", "a damper at the tip"},
           {"operating_amplitude", "number", "m", "tip amplitude for the stress check"},
       },
       "type"},
      {"bar_section", "A bar section: rectangle {b, d} or round {diameter}.",
       {{"b", "number", "m", "width"},
        {"d", "number", "m", "depth (bending direction)"},
        {"diameter", "number", "m", "diameter of a round bar"}}},
      {"tip", "A tip body {mass, inertia, offset} or {cylinder, axis, offset}.",
       {{"mass", "number", "kg", "tip mass"},
        {"inertia", "[number] | [[number]]", "kg*m^2", "tip inertia"},
        {"offset", "number", "m", "tip CG beyond the bar end"},
        {"cylinder", "{cylinder}", "", "a steel cylinder as the tip"},
        {"axis", "word", "", "cylinder axis relative to the bar", opt, {"along", "across"}}}},
      {"cylinder", "A cylinder.",
       {{"diameter", "number", "m", "diameter", req},
        {"length", "number", "m", "length", req},
        {"density", "number", "kg/m^3", "density (default steel)"}}},
      {"damper", "A damper at the bar tip.",
       {{"type", "word", "", "damper kind", req, {"dashpot", "elastomer_pad"}},
        {"c", "number", "N*s/m", "damping coefficient", req}}},
      {"tuning", "Length from a target frequency.",
       {{"frequency_hz", "number", "Hz", "target frequency", req},
        {"plane", "word", "", "bending plane", opt, {"y", "z"}},
        {"by", "word", "", "by FE or by formula", opt, {"fe", "formula"}}}},
  };
}

std::vector<Table> loads_and_measurements() {
  return {
      {"load.force", "A harmonic force and moment at a point.",
       {{"type", "word", "", "load type", req, {"force"}},
        {"at", "text", "", "POINT", req},
        {"force", "vec3", "N", "force amplitudes [Fx, Fy, Fz]"},
        {"force_phase_deg", "vec3", "deg", "force phases"},
        {"moment", "vec3", "N*m", "moment amplitudes [Mx, My, Mz]"},
        {"moment_phase_deg", "vec3", "deg", "moment phases"}},
       "type"},
      {"load.unbalance", "A rotating unbalance (force grows with the square of the speed).",
       {{"type", "word", "", "load type", req, {"unbalance"}},
        {"at", "text", "", "POINT", req},
        {"mass_eccentricity", "number", "kg*m", "unbalance m*e", req},
        {"axis", "vec3", "", "spin axis", req},
        {"phase_deg", "number", "deg", "phase"}},
       "type"},
      {"load.spectrum", "A tabulated force spectrum from a CSV file.",
       {{"type", "word", "", "load type", req, {"spectrum"}},
        {"at", "text", "", "POINT", req},
        {"file", "text", "", "CSV file: f_hz, Fx_re, Fx_im, ...", req}},
       "type"},
      {"load.pressure", "A pressure on shells.",
       {{"type", "word", "", "load type", req, {"pressure"}},
        {"on", "text", "", "PLATFORM, MESH or SET", req},
        {"pressure", "number", "Pa", "pressure amplitude", req},
        {"phase_deg", "number", "deg", "phase"}},
       "type"},
      {"load.base_motion", "A prescribed harmonic motion of the supports (the base).",
       {{"type", "word", "", "load type", req, {"base_motion"}},
        {"supports", "any", "", "all, or a list of node and node-set names"},
        {"quantity", "word", "", "what amplitude is", req,
         {"displacement", "velocity", "acceleration"}},
        {"directions", "[word]", "", "directions", req, kDirections},
        {"amplitude", "[number]", "m, m/s or m/s^2", "one per direction", req},
        {"phase_deg", "[number]", "deg", "one per direction"},
        {"about", "vec3", "m", "centre of the base's rotations"}},
       "type"},
      {"measurement", "A measured time-history CSV file (docs/measurements.md).",
       {{"file", "text", "", "CSV file path", req},
        {"time_column", "text", "", "the time column (or sample_rate)"},
        {"sample_rate", "number", "Hz", "sampling rate (or time_column)"},
        {"channels", "[{channel}]", "", "channels", req}}},
      {"channel", "One measured channel.",
       {{"column", "text", "", "CSV column name", req},
        {"at", "text", "", "POINT", req},
        {"direction", "word", "", "direction", req, kDirections},
        {"quantity", "word", "", "measured quantity", req,
         {"displacement", "velocity", "acceleration"}},
        {"scale", "number", "", "factor to SI units"}}},
  };
}

std::vector<Table> response_analyses() {
  return {
      {"analysis.modal", "Natural frequencies and mode shapes.",
       {type("modal"), kName,
        {"modes", "integer", "", "number of lowest modes (or band_hz)"},
        {"band_hz", "[number]", "Hz", "all modes in [f1, f2]"},
        {"shift_hz", "number", "Hz", "eigensolver shift"},
        {"allow_rigid_modes", "boolean", "", "accept rigid-body modes"}},
       "type"},
      {"analysis.harmonic", "Frequency response to harmonic loads.",
       {type("harmonic"), kName,
        {"loads", "[text] | text", "", "load sets", req},
        {"frequency_hz", "{frequency_range}", "Hz", "frequency grid", req},
        {"method", "word", "", "solution method", opt, {"auto", "direct", "modal"}},
        {"modes", "integer", "", "modes of the modal method"},
        {"modal_damping", "number", "", "modal damping ratio"},
        {"spin_hz", "number", "Hz", "rotor speed (gyroscopics)"},
        {"outputs", "[{output}]", "", "response outputs", req},
        {"rms_band_hz", "[number]", "Hz", "band of the RMS [f1, f2]"},
        {"ods_hz", "[number]", "Hz", "frequencies of operating deflection shapes"}},
       "type"},
      {"analysis.static", "Static response (force, pressure, gravity).",
       {type("static"), kName,
        {"loads", "[text] | text", "", "load sets"},
        {"gravity", "vec3", "m/s^2", "gravity acceleration [gx, gy, gz]"},
        {"outputs", "[{output}]", "", "displacement outputs"}},
       "type"},
  };
}

std::vector<Table> measurement_analyses() {
  return {
      {"analysis.identify", "Forces identified from measured spectra.",
       {type("identify"), kName,
        {"measurement", "any", "", "measurement name(s)"},
        {"at", "any", "", "POINT of the identified force"},
        {"directions", "any", "", "force directions"},
        {"band_hz", "any", "Hz", "band [f1, f2]"},
        {"method", "any", "", "exact, least squares, Tikhonov"},
        {"lambda", "any", "", "Tikhonov regularisation"},
        {"noise", "any", "", "noise level"},
        {"tone_threshold", "any", "", "tone detection threshold"},
        {"tone_relative_threshold", "any", "", "relative tone threshold"}},
       "type"},
      {"analysis.evaluate", "Before/after band-pass evaluation of measurements.",
       {type("evaluate"), kName,
        {"before", "any", "", "measurement before"},
        {"after", "any", "", "measurement after"},
        {"band_hz", "any", "Hz", "band-pass [f1, f2]"},
        {"order", "any", "", "Butterworth order"},
        {"zero_phase", "any", "", "forward-backward filtering"},
        {"running_hz", "any", "Hz", "running speed"},
        {"skip_s", "any", "s", "seconds skipped at the start"},
        {"segment_length", "any", "", "segment length"}},
       "type"},
      {"analysis.simulate", "A simulated measurement record.",
       {type("simulate"), kName,
        {"measurement", "any", "", "the measurement to write"},
        {"duration", "any", "s", "record length"},
        {"tones", "[{tone}]", "", "tonal loads"},
        {"random", "[{random_force}]", "", "random forces"},
        {"noise", "any", "", "sensor noise"},
        {"seed", "any", "", "random seed"}},
       "type"},
  };
}

std::vector<Table> design_analyses() {
  return {
      {"analysis.optimise", "Absorber design by optimisation.",
       {type("optimise"), kName,
        {"loads", "[text] | text", "", "load sets"},
        {"frequency_hz", "{design_frequencies}", "Hz", "tones, or a band"},
        {"outputs", "[{weighted_output}]", "", "outputs of the objective"},
        {"objective", "word", "", "objective", opt, {"rms", "peak", "h2"}},
        {"variables", "[{design_variable}]", "", "design variables"},
        {"method", "word", "", "optimiser", opt, {"ipopt", "nelder_mead", "both"}},
        {"constraints", "{constraints}", "", "design constraints"},
        {"max_iterations", "integer", "", "iteration limit"},
        {"size_bars", "{bar_sizing}", "", "bars sized for the designed lumped absorbers"},
        {"reduction", "{reduction}", "", "Craig-Bampton reduction"},
        {"placement", "name->[text]", "", "candidate mounting POINTs per bar"},
        {"placement_rule", "word", "", "placement search", opt,
         {"rank", "enumerate", "objective"}},
        {"compare_rigid", "boolean", "", "compare with a rigid frame"},
        {"speed_hz", "{speed_band}", "Hz", "machine speed range"},
        {"no_amplification", "boolean | word", "",
         "never amplify the untreated response (true, or per_output)", opt, {"per_output"}},
        {"scenarios", "{scenarios}", "", "mount-stiffness scenarios"},
        {"starts", "{starts}", "", "multi-start settings"},
        {"refine_rounds", "integer", "", "refinement rounds (0 to 10)"}},
       "type"},
  };
}

std::vector<Table> model_analyses() {
  return {
      {"analysis.sensitivity", "Sensitivities of the modes to parameters.",
       {type("sensitivity"), kName,
        {"modes", "integer", "", "number of modes"},
        {"parameters", "[{parameter}]", "", "parameters"},
        {"cluster_tolerance", "number", "", "relative gap of repeated eigenvalues"}},
       "type"},
      {"analysis.update", "Model updating to measured frequencies.",
       {type("update"), kName,
        {"modes", "integer", "", "number of modes"},
        {"parameters", "[{bounded_parameter}]", "", "parameters with bounds"},
        {"targets", "[{target}]", "", "measured frequencies"},
        {"tolerance_percent", "number", "%", "accepted frequency error"},
        {"max_iterations", "integer", "", "iteration limit"},
        {"min_mac", "number", "", "smallest accepted MAC"}},
       "type"},
      {"analysis.campbell", "Campbell diagram over a rotor's speed.",
       {type("campbell"), kName,
        {"speed_hz", "{speed_range}", "Hz", "speed range"},
        {"speeds_hz", "[number]", "Hz", "speeds"},
        {"modes", "integer", "", "number of modes"},
        {"band_hz", "[number]", "Hz", "band [f1, f2]"},
        {"rotor_body", "text", "", "the BODY carrying the rotor"},
        {"excitation_orders", "[number]", "", "excitation orders"},
        {"modal_damping", "number", "", "modal damping ratio"}},
       "type"},
      {"frequency_range", "A frequency grid.",
       {{"from", "number", "Hz", "lowest frequency", req},
        {"to", "number", "Hz", "highest frequency", req},
        {"points", "integer", "", "number of points"},
        {"spacing", "word", "", "grid spacing", opt, {"linear", "log"}},
        {"resonance_points", "integer", "", "extra points around each resonance"},
        {"include", "[number]", "Hz", "extra frequencies"}}},
      {"output", "A response output.",
       {{"at", "text", "", "POINT", req},
        {"directions", "[word]", "", "directions", req, kDirections},
        {"quantity", "word", "", "response quantity", opt,
         {"displacement", "velocity", "acceleration"}},
        {"motion", "word", "", "absolute or relative to the base", opt, {"absolute", "relative"}}}},
      {"weighted_output", "An output of the design objective.",
       {{"at", "text", "", "POINT", req},
        {"directions", "[word]", "", "directions", req, kDirections},
        {"quantity", "word", "", "response quantity", opt,
         {"displacement", "velocity", "acceleration"}},
        {"motion", "word", "", "absolute or relative to the base", opt, {"absolute", "relative"}},
        {"weight", "number", "", "weight in the objective (default 1)"}}},
  };
}

std::vector<Table> design_parts() {
  return {
      {"design_frequencies", "Design frequencies: tones, or a band {from, to, points}.",
       {{"tones", "[number]", "Hz", "frequencies"},
        {"from", "number", "Hz", "lowest frequency"},
        {"to", "number", "Hz", "highest frequency"},
        {"points", "integer", "", "number of points (default 50)"}}},
      {"design_variable", "A design variable.",
       {{"absorber", "text", "", "an absorber name", req},
        {"parameter", "text", "", "k_x, c_x, ... (lumped) or length, b, d, ... (bar)", req},
        {"lower", "number", "", "lower bound", req},
        {"upper", "number", "", "upper bound", req}}},
      {"constraints", "Design constraints.",
       {{"space", "name->number", "m", "available length per bar absorber"},
        {"min_section", "number", "m", "smallest section dimension"},
        {"allowable_stress", "number", "Pa", "allowable bending stress"},
        {"safety_factor", "number", "", "on the allowable stress (>= 1)"},
        {"tip_clearance", "number", "m", "largest tip amplitude"},
        {"mass_budget", "number", "kg", "largest total absorber mass"}}},
      {"speed_band",
       "A speed range {nominal, range_percent, points} or {from, to, nominal, points}.",
       {{"nominal", "number", "Hz", "nominal speed"},
        {"range_percent", "number", "%", "half-width around nominal"},
        {"from", "number", "Hz", "lowest speed"},
        {"to", "number", "Hz", "highest speed"},
        {"points", "integer", "", "number of speeds (default 9)"}}},
      {"starts", "Multi-start settings.",
       {{"case", "boolean", "", "start from the case's values"},
        {"tuned", "boolean", "", "start from the classical tuning"},
        {"space_filling", "integer", "", "space-filling starts (0 to 64)"},
        {"seed", "integer", "", "random seed"}}},
      {"scenarios", "Mount-stiffness scenarios (worst case).",
       {{"mount_stiffness_percent", "number", "%", "spread of the mount rates", req}}},
      {"reduction", "A Craig-Bampton reduction of the frame.",
       {{"method", "word", "", "reduction method", req, {"craig_bampton"}},
        {"cutoff_hz", "number", "Hz", "fixed-interface modes up to (or modes)"},
        {"modes", "integer", "", "number of fixed-interface modes (or cutoff_hz)"},
        {"band_hz", "[number]", "Hz", "band of the full-model check"}}},
      {"bar_sizing", "Bars sized for designed lumped absorbers.",
       {{"section", "{bar_sizing_section}", "", "bar section", req},
        {"material", "text", "", "a material name", req},
        {"tip_mass", "number", "kg", "tip mass", req}}},
      {"bar_sizing_section", "A rectangular bar section.",
       {{"b", "number", "m", "width", req}, {"d", "number", "m", "depth", req}}},
  };
}

std::vector<Table> analysis_parts() {
  return {
      {"tone", "A tonal load of a simulated record.",
       {{"loads", "[text]", "", "load sets", req},
        {"frequency_hz", "number", "Hz", "tone frequency", req}}},
      {"random_force", "A random force of a simulated record.",
       {{"at", "text", "", "POINT", req},
        {"band_hz", "[number]", "Hz", "band [f1, f2]", req},
        {"psd", "vec3", "N^2/Hz", "force PSDs [Sx, Sy, Sz]", req}}},
      {"parameter", "A model parameter: one target key and its property.",
       {{"region", "text", "", "a platform, mesh or member group"},
        {"section", "text", "", "a section name"},
        {"mounts", "text | [text]", "", "mounts"},
        {"body", "text", "", "a body name"},
        {"absorber", "text", "", "an absorber name"},
        {"property", "text", "", "E, rho, thickness, h, k_z, mass, Izz, length, ...", req}}},
      {"bounded_parameter", "A model parameter with bounds.",
       {{"region", "text", "", "a platform, mesh or member group"},
        {"section", "text", "", "a section name"},
        {"mounts", "text | [text]", "", "mounts"},
        {"body", "text", "", "a body name"},
        {"absorber", "text", "", "an absorber name"},
        {"property", "text", "", "E, rho, thickness, h, k_z, mass, Izz, length, ...", req},
        {"lower", "number", "", "lower bound"},
        {"upper", "number", "", "upper bound"}}},
      {"target", "A measured frequency, paired by direction or by shape.",
       {{"frequency_hz", "number", "Hz", "measured frequency", req},
        {"direction", "word", "", "dominant direction", opt, {"x", "y", "z"}},
        {"order", "integer", "", "order among the modes of that direction"},
        {"weight", "number", "", "weight (default 1)"},
        {"shape", "[{measured_value}]", "", "measured shape"}}},
      {"measured_value", "One measured shape value.",
       {{"at", "text", "", "POINT", req},
        {"direction", "word", "", "direction", req, {"x", "y", "z"}},
        {"value", "number", "", "shape value", req}}},
      {"speed_range", "A speed range.",
       {{"from", "number", "Hz", "lowest speed", req},
        {"to", "number", "Hz", "highest speed", req},
        {"points", "integer", "", "number of speeds"}}},
  };
}

std::vector<Table> shells_and_meshes() {
  return {
      {"platform", "A generated cantilevered platform (deck, beams, braces).",
       {{"length", "number", "m", "deck length", req},
        {"width", "number", "m", "deck width", req},
        {"origin", "vec3", "m", "origin [x, y, z]"},
        {"shell", "text", "", "shell section name", req},
        {"element_size", "number", "m", "element size (or divisions)"},
        {"divisions", "[integer]", "", "[nx, ny]"},
        {"node_plane", "word", "", "node plane", opt, {"mid_surface", "underside"}},
        {"edge_beams", "any", "", "{section, material}"},
        {"stiffeners", "any", "", "[{name, y, section, material}]"},
        {"cross_beams", "any", "", "[{name, x, section, material}]"},
        {"braces", "any", "", "[{name, wall_point, x, y, section, material, elements}]"},
        {"root", "any", "", "edge, free or {y: [..]}"},
        {"points", "any", "m", "named points {NAME: [x, y]}"},
        {"triangles", "boolean", "", "triangular elements"},
        {"element", "word", "", "deck shell element", opt, {"mitc4", "mitc3", "mitc9"}}}},
      {"mesh", "A Gmsh MSH 4.1 mesh with its groups' sections.",
       {{"file", "text", "", "the .msh file", req},
        {"shells", "any", "", "[{group, section}]"},
        {"members", "any", "", "[{group, section, material, up, offset}]"}}},
  };
}

// clang-format on

/// Built once; tables are looked up by id.
struct Registry {
  std::vector<Table> all;
  std::map<std::string, std::size_t, std::less<>> by_id;
  std::map<std::string, std::vector<std::string>, std::less<>> names;
  std::map<std::string, detail::KeysByType, std::less<>> typed;
  std::map<std::string, std::vector<std::string>, std::less<>> type_names;
  std::map<std::string, std::vector<std::string>, std::less<>> words;  ///< "table/key"
  Registry() {
    // Table order: the typed tables of one kind in the order of their type's index (the
    // analyses: AnalysisType order).
    for (auto part :
         {top_level, definitions, bodies_and_damping, links, absorbers, loads_and_measurements,
          response_analyses, measurement_analyses, design_analyses, model_analyses, design_parts,
          analysis_parts, shells_and_meshes}) {
      for (Table& t : part()) all.push_back(std::move(t));
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Table& t = all[i];
      TMDFE_ASSERT(by_id.emplace(std::string(t.id), i).second);
      std::vector<std::string>& n = names[std::string(t.id)];
      for (const Key& k : t.keys) {
        n.emplace_back(k.name);
        words[std::string(t.id) + "/" + std::string(k.name)].assign(k.allowed.begin(),
                                                                    k.allowed.end());
      }
      if (!t.type_key.empty()) {
        const auto dot = t.id.find('.');
        TMDFE_ASSERT(dot != std::string_view::npos && t.keys.front().name == t.type_key);
        const std::string kind(t.id.substr(0, dot)), type(t.id.substr(dot + 1));
        typed[kind].emplace_back(type, n);
        type_names[kind].push_back(type);
      }
    }
  }
};

const Registry& index() {
  static const Registry i;
  return i;
}

}  // namespace

const std::vector<Table>& tables() { return index().all; }

const Table& table(std::string_view id) {
  const auto it = index().by_id.find(id);
  TMDFE_ASSERT(it != index().by_id.end());
  return index().all[it->second];
}

const std::vector<std::string>& names(std::string_view id) {
  const auto it = index().names.find(id);
  TMDFE_ASSERT(it != index().names.end());
  return it->second;
}

const detail::KeysByType& by_type(std::string_view kind) {
  const auto it = index().typed.find(kind);
  TMDFE_ASSERT(it != index().typed.end());
  return it->second;
}

const std::vector<std::string>& types(std::string_view kind) {
  const auto it = index().type_names.find(kind);
  TMDFE_ASSERT(it != index().type_names.end());
  return it->second;
}

const std::vector<std::string>& words(std::string_view id, std::string_view key) {
  const auto it = index().words.find(std::string(id) + "/" + std::string(key));
  TMDFE_ASSERT(it != index().words.end() && !it->second.empty());
  return it->second;
}

}  // namespace tmdfe::study::keys
