#pragma once
/// \file Checked access to a yaml-cpp document for study::read_case: every value carries its
/// key path ("members[2].section") and 1-based file position, and every reader throws
/// InputError("file:line:col: key.path: value; expected rule. hint") on a bad value.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/error.h"
#include "common/types.h"

namespace tmdfe::study::detail {

/// One YAML value with its key path and position (the value's own position, or its key's
/// when the value is empty).
class Field {
 public:
  Field(const std::string& file, YAML::Node node, std::string path, SourceLocation where);
  /// The document root (path "").
  static Field root(const std::string& file, const YAML::Node& node);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const SourceLocation& where() const { return where_; }
  const std::string& file() const { return *file_; }

  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }
  bool is_scalar() const { return node_.IsDefined() && node_.IsScalar(); }
  bool is_list() const { return node_.IsDefined() && node_.IsSequence(); }
  bool is_map() const { return node_.IsDefined() && node_.IsMap(); }

  /// The value as quoted in messages: the scalar text, or "a list", "a mapping", "no value".
  std::string shown() const;
  /// Items of a list (the value must be a list; `what` names the expected list).
  std::vector<Field> items(std::string_view what) const;

  /// Throws InputError(where, path, what); with an empty path the key path part is omitted.
  [[noreturn]] void fail(const std::string& what) const;
  /// Throws "shown(); expected <rule>".
  [[noreturn]] void fail_expected(const std::string& rule) const;

  /// A field for `value` under `key` (position of the value, or of the key when empty).
  Field child(const std::string& key, const YAML::Node& key_node, const YAML::Node& value) const;

 private:
  const std::string* file_;
  YAML::Node node_;
  std::string path_;
  SourceLocation where_;
};

/// A mapping whose keys are plain, unique scalars.
class MapField {
 public:
  struct Entry {
    std::string key;
    SourceLocation key_where;
    Field value;
  };

  /// `what` describes the expected mapping for the type error ("a material {E, nu, rho}").
  /// An empty (null) value is accepted as an empty mapping when `null_is_empty`.
  MapField(const Field& f, std::string_view what, bool null_is_empty = false);

  /// Unknown key → InputError at the key, listing the allowed keys and a near match.
  void allow_only(std::initializer_list<std::string_view> keys) const;
  /// The same; `qualifier` follows "unknown key" in the message (" for type harmonic").
  void allow_only(const std::vector<std::string>& keys, std::string_view qualifier = {}) const;
  std::optional<Field> find(std::string_view key) const;
  /// The value of a required key (missing → InputError at the mapping).
  Field require(std::string_view key) const;
  const std::vector<Entry>& entries() const { return entries_; }
  const Field& field() const { return field_; }
  /// The key itself as a field (for errors about a name given as a key).
  Field key(const Entry& e) const;
  /// Path of a key of this mapping.
  std::string path_of(std::string_view key) const;

 private:
  Field field_;
  std::vector<Entry> entries_;
};

/// Keys allowed per value of a mapping's `type` key, e.g. {"modal", {"type", "modes"}}.
using KeysByType = std::vector<std::pair<std::string, std::vector<std::string>>>;
/// MapField::allow_only with the keys of `type`; a key that belongs to another type is
/// reported as "unknown key for type <type> (a key of type <other>)".
void allow_only_for_type(const MapField& m, const std::string& type, const KeysByType& keys);

/// A finite number in YAML plain-scalar form ("+1.5e3", ".5"; not ".inf", "0x10").
bool parse_number(std::string_view s, double& v);
/// One of `words`, as its index ("'w'; expected one of: a, b. Did you mean 'a'?" otherwise).
std::size_t choice(const Field& f, const std::vector<std::string>& words, std::string_view what);
/// A finite number whose magnitude is at most magnitude_limit(unit).
double number(const Field& f, std::string_view unit);
double positive(const Field& f, std::string_view symbol, std::string_view unit);
double non_negative(const Field& f, std::string_view symbol, std::string_view unit);
int integer(const Field& f);
bool boolean(const Field& f);
/// Any scalar as text (quoted or not).
std::string text(const Field& f, std::string_view what);
/// A list of numbers whose length is one of `sizes`.
std::vector<double> numbers(const Field& f, std::initializer_list<std::size_t> sizes,
                            std::string_view what, std::string_view unit);
/// [x, y, z].
Vec3 vec3(const Field& f, std::string_view what, std::string_view unit);
/// A non-zero [x, y, z] (not normalised).
Vec3 direction(const Field& f, std::string_view what);
/// A scalar naming one of `known` (e.g. a section); unknown → the known names, closest first.
std::string reference(const Field& f, const std::vector<std::string>& known, std::string_view what);

/// The largest plausible magnitude of a value in `unit` ("Hz": 1e6, "Pa": 1e13, "kg": 1e9,
/// "m": 1e5, ...; 1e15 for units without a limit of their own): a value beyond it is a unit
/// mistake or a typo, and it would overflow the matrices. docs/case-format.md lists them.
double magnitude_limit(std::string_view unit);

/// The plausible range of one kind of value (docs/case-format.md, "Plausibility ranges").
struct Plausible {
  double min, max;
  const char* what;  ///< "Young's modulus (soft foam to 10x diamond)"
};
inline constexpr Plausible kYoungsModulus{1e3, 1e13, "Young's modulus (soft foam to 10x diamond)"};
inline constexpr Plausible kDensity{1.0, 1e5, "density (light foam to 4x osmium)"};
inline constexpr Plausible kSectionSize{1e-6, 10.0, "section dimension (1 um to 10 m)"};
inline constexpr Plausible kThickness{1e-6, 10.0, "shell thickness (1 um to 10 m)"};
inline constexpr Plausible kLossFactor{0.0, 10.0, "loss factor"};
inline constexpr Plausible kRayleighBeta{0.0, 0.1, "Rayleigh beta (0.1 s damps 100 Hz at zeta = 31)"};

/// A number within `range`; else InputError "v; expected symbol > 0 (unit)" (or ">= 0", for a
/// range from 0) or "v; expected min <= symbol <= max (unit): the plausible range of <what>".
double plausible(const Field& f, std::string_view symbol, std::string_view unit,
                 const Plausible& range);

/// True for the names tmdfe accepts: letters, digits, '_' and '-'.
bool is_valid_name(std::string_view s);
/// Throws unless the text is a valid name; `what` is "node", "body", ...
void check_name(const Field& f, const std::string& name, std::string_view what);

/// "%.6g"-formatted numbers: "2.1e+11", "[1, 0, 0]".
std::string fmt(double v);
std::string fmt(const Vec3& v);

/// Optimal-string-alignment edit distance, case-insensitive, when it is at most `limit`;
/// limit + 1 otherwise. Costs O(min(|a|, |b|)·limit) time and O(|b|) memory.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit);
/// "; known: a, b, c" with candidates ordered by closeness to `wanted` (at most 10 shown),
/// then ". Did you mean 'x'?" when one is a near miss. `none` is used when empty.
std::string known_list(std::string_view wanted, const std::vector<std::string>& candidates,
                       std::string_view label, std::string_view none);
/// " Did you mean 'x'?" or "".
std::string did_you_mean(std::string_view wanted, const std::vector<std::string>& candidates);

}  // namespace tmdfe::study::detail
