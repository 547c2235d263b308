#pragma once
/// \file The case format's key tables: for each mapping of a case file, its keys in the order
/// the "allowed keys" messages list them, each with its value form, unit, description, whether
/// it is required and its allowed words. One source of truth for two users:
///  - the reader checks unknown keys against them: `m.allow_only(keys::names("material"))`,
///    `allow_only_for_type(m, type, keys::by_type("analysis"))`;
///  - the schema generator (study/case/schema/, `tmdfe_case_schema`) prints them as the JSON
///    Schema docs/case.schema.json, which tests/schema/ keeps equal to its output.
///
/// ADDING A KEY is one line in case_keys.cpp, in the table of its mapping, at the place the
/// "allowed keys" message should list it, e.g.
///     {"loss_factor", "number", "", "hysteretic loss factor eta"},
///     {"element", "word", "", "shell element", opt, {"mitc4", "mitc9"}},
/// and a new type of a typed mapping (an analysis or load type, a section shape) is one more
/// table "analysis.<type>" / "load.<type>" / "section.<shape>" listing the type key first.
/// Then regenerate the schema: build/study/case/schema/tmdfe_case_schema > docs/case.schema.json
/// (the ctest test case_schema_up_to_date fails until you do).
///
/// Value forms (Key::value), a small grammar the generator reads:
///   number | integer | boolean | text | word (one of Key::allowed) | vec3 ([x, y, z]) | null
///   | any (not described further: the reader checks it; a fallback, see the table comment)
///   [F]          a list of F (an empty value `key:` counts as an empty list)
///   {table}      a mapping with the keys of `table`; {kind} with tables kind.<type> is one
///                of them chosen by the table's type key (`type: modal`, `shape: tube`)
///   name->F      a mapping of user-chosen names to F (an empty value counts as empty)
///   F | G        either;   (F)   grouping
///   F?           F or an empty value
/// The reader's value checks (ranges, references, units) stay in its read_* functions; the
/// forms here are what a JSON-Schema-aware editor can check while typing.
#include <string>
#include <string_view>
#include <vector>

#include "study/case/read_case_yaml.h"

namespace tmdfe::study::keys {

/// One key of a mapping.
struct Key {
  std::string_view name;
  std::string_view value;        ///< value form (grammar above)
  std::string_view unit;         ///< SI unit of a number ("Pa", "kg*m^2"); "" if none
  std::string_view description;  ///< one line, from docs/case-format.md
  bool required = false;
  /// The words of a `word` value. The reader takes them through keys::words() and maps a
  /// word's index to its enum: append new words, do not reorder.
  std::vector<std::string_view> allowed = {};
};
inline constexpr bool req = true;   ///< Key::required
inline constexpr bool opt = false;  ///< not required

/// The keys of one mapping. A typed table ("analysis.modal") is one alternative of the kind
/// before the dot, chosen by the value of its first key (type_key: "type" or "shape").
struct Table {
  std::string_view id;
  std::string_view description;
  std::vector<Key> keys;
  std::string_view type_key = {};  ///< for typed tables: the key whose value picks the table
};

/// Every table, the top level ("case") first.
const std::vector<Table>& tables();
/// The table `id` (a broken invariant if there is none).
const Table& table(std::string_view id);
/// Its key names in order (what MapField::allow_only takes).
const std::vector<std::string>& names(std::string_view id);
/// The typed tables "<kind>.<type>" as {type, key names}, in table order.
const detail::KeysByType& by_type(std::string_view kind);
/// Their types, in the same order ("modal", "harmonic", ...).
const std::vector<std::string>& types(std::string_view kind);
/// The allowed words of key `key` of table `id` (what detail::choice takes).
const std::vector<std::string>& words(std::string_view id, std::string_view key);

}  // namespace tmdfe::study::keys
