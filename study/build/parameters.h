#pragma once
/// \file Case parameters (ParameterDef) resolved on a built model to fem::ModelParameters,
/// the eigen problem of a case at a parameter vector, and modal sensitivities (sensitivity
/// and update analyses).
#include <string>
#include <vector>

#include "absorber/bar_absorber.h"
#include "fem/parameters.h"
#include "study/build/build_model.h"
#include "study/build/system.h"
#include "study/case/case.h"

namespace tmdfe::study {

/// A case parameter resolved on a built model: a fem::ModelParameter (name, unit, value, the
/// entries whose matrices depend on it). A bar absorber's dimension is a field of the bar's
/// spec (BuiltAbsorber::spec, the one truth of the bar's geometry): setting it edits the spec
/// and regenerates the bar (absorber::regenerate_bar_absorber), so it needs the BuiltModel and
/// its inherited set and get are empty; use set_parameter, parameter_value and fem_parameter.
/// Every other parameter's set and get act on the fem::Model alone.
struct CaseParameter : fem::ModelParameter {
  Index bar = -1;  ///< index into BuiltModel::absorbers of the bar it edits; -1: not a bar's
  absorber::BarParameter field = absorber::BarParameter::length;  ///< the spec field (bar ≥ 0)
};

/// The bar spec field of a case parameter property ("width", "depth", "diameter", "length",
/// "tip_mass", "tip_length", "loss_factor", "damper"; the reader checked the name).
absorber::BarParameter bar_parameter(const std::string& property);

/// Sets p to `value` in `m` (a bar's dimension: in its spec, then regenerates the bar).
void set_parameter(BuiltModel& m, const CaseParameter& p, double value);
/// p's current value in `m` (a bar's dimension: its spec's field).
double parameter_value(const BuiltModel& m, const CaseParameter& p);
/// p as a fem::ModelParameter on m.model, for fem::parameter_derivative: a bar's dimension
/// sets the field in a copy of the bar's spec in `m` and regenerates the bar from it.
fem::ModelParameter fem_parameter(const BuiltModel& m, const CaseParameter& p);

/// One CaseParameter per definition, in order. Throws InputError at the definition
/// for a target with no elements, a property that does not apply to it (e.g. thickness of a
/// beam region, depth of a round bar), a target whose elements do not share one value, or a
/// parameter whose value is 0.
///
/// What each `set` keeps consistent:
///   - section dimensions: SectionProperties of every beam of the section (the beam's own ν);
///     platform beams whose depth is that dimension keep their tops on the deck (their
///     centroid offset and the braces meeting them follow, unless centroid_from_top is given);
///   - platform deck thickness: the beams stay under the deck's underside (node_plane
///     underside: the shell offset t/2 follows; mid_surface: the beam offsets follow);
///   - bar absorbers (width, depth, diameter, length, tip_mass): the bar's spec, regenerated
///     into its beams, tip mass and dashpot (a length moves the bar's nodes along its axis; the
///     root, the only linked node, stays; the tip body and dashpot move with the tip).
std::vector<CaseParameter> resolve_parameters(const Case& c, const BuiltModel& m,
                                              const std::vector<ParameterDef>& defs);

/// Resolves the parameters of every sensitivity and update analysis (discarding them), so
/// that a bad definition stops the run before any solve (`tmdfe check` and run_analyses).
void check_parameters(const Case& c, const BuiltModel& m);

/// The values of `params` in the model they were resolved on.
Vector parameter_values(const std::vector<CaseParameter>& params);

/// The model with every parameter set to values(i), in order (a copy). Parameters that set
/// the same property of the same entries (E of a platform and E of one of its beams) overlap:
/// the later one wins, so a parameter vector with overlaps does not vary each one alone
/// (fine for sensitivities, which differentiate one parameter at a time; an update should
/// not fit overlapping parameters).
BuiltModel model_at(const BuiltModel& m, const std::vector<CaseParameter>& params,
                    const Vector& values);

/// The case's system at a parameter vector: model_at → assemble → reduce with the
/// constraints of `base` (which do not depend on the parameters) → Rayleigh C, mass
/// properties. No mechanism check (the base system had one).
struct ParameterSystem {
  BuiltModel model;
  System system;
};
ParameterSystem system_at(const Case& c, const BuiltModel& m, const System& base,
                          const std::vector<CaseParameter>& params, const Vector& values);

/// Lowest modes of a system and their sensitivities to each parameter.
struct ParameterModes {
  Vector lambda;          ///< ω² (rad²/s²), ascending
  Vector freq_hz;         ///< natural frequencies (Hz)
  Matrix modes;           ///< reduced, mass-normalised, n_reduced × n_modes
  Matrix effective_mass;  ///< n_modes × 6 (kg, kg·m²): x y z rx ry rz about the centre of mass
  std::vector<int> dominant;  ///< per mode: direction 0..5 of the largest effective mass
  Matrix dlambda;             ///< ∂λ/∂p, n_modes × n_params (rad²/s² per unit p)
  Matrix dfreq_hz;            ///< ∂f/∂p, n_modes × n_params (Hz per unit p)
  /// Cluster id per mode (modes sharing an id are repeated within the tolerance); -1 simple.
  /// Within a cluster, column j of dfreq_hz holds the sorted branch slopes for parameter j
  /// (solver::eigen_sensitivity), not per-mode values.
  std::vector<int> cluster;
};

/// Solves the lowest n_modes of (s.K, s.M) (NumericalError on failure) and, per parameter,
/// reduces ∂K/∂p, ∂M/∂p through s.constraints for solver::eigen_sensitivity. `m` is the
/// model `s` was assembled from, with the parameters at `values`. cluster_tolerance: relative
/// eigenvalue gap under which modes count as repeated.
ParameterModes modes_and_sensitivities(const BuiltModel& m, const System& s,
                                       const std::vector<CaseParameter>& params,
                                       const Vector& values, int n_modes,
                                       double cluster_tolerance = 1e-4);

/// Reduced ∂K/∂p and ∂M/∂p (Tᵀ A T) of one parameter at `value` (the model's current value).
std::pair<SparseMatrix, SparseMatrix> reduced_parameter_derivative(const BuiltModel& m,
                                                                   const fem::Constraints& con,
                                                                   const CaseParameter& p,
                                                                   double value);

/// Mode tracking: for each column of modes0 (at p₀), the column of modes1 (at p₁) that it
/// pairs with by M-weighted MAC (greedy on the largest MAC, each used once), or -1 when the
/// best MAC is below min_mac. Both sets reduced on the same constraints; M is either system's.
std::vector<Index> track_modes(const Matrix& modes0, const Matrix& modes1, const SparseMatrix& M,
                               double min_mac = 0.5);

}  // namespace tmdfe::study
