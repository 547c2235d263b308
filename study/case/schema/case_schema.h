#pragma once
/// \file The JSON Schema (draft 2020-12) of the case format, built from the key tables of
/// study/case/case_keys.h: one $defs entry per table, typed tables joined by their type key.
#include <nlohmann/json.hpp>

namespace tmdfe::study::schema {

/// The whole schema document, keys in a fixed order (so its text is reproducible).
nlohmann::ordered_json case_schema();

}  // namespace tmdfe::study::schema
