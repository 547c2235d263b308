#include "case_schema.h"

#include <cctype>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "study/case/case_keys.h"

namespace tmdfe::study::schema {

namespace {

using Json = nlohmann::ordered_json;
using keys::Key;
using keys::Table;

/// Ids of the typed kinds ("analysis" for the tables "analysis.modal", ...).
std::set<std::string, std::less<>> typed_kinds() {
  std::set<std::string, std::less<>> out;
  for (const Table& t : keys::tables()) {
    if (!t.type_key.empty()) out.emplace(t.id.substr(0, t.id.find('.')));
  }
  return out;
}

/// Recursive-descent reader of the value-form grammar of case_keys.h:
///   alt := post (" | " post)* ;  post := term "?"? ;
///   term := "[" alt "]" | "{" id "}" | "name->" term | "(" alt ")" | primitive
class FormParser {
 public:
  FormParser(const Key& key, const std::set<std::string, std::less<>>& kinds)
      : key_(key), s_(key.value), kinds_(kinds) {}

  Json parse() {
    Json j = alternatives();
    if (pos_ != s_.size()) fail("trailing text");
    return j;
  }

 private:
  Json alternatives() {
    Json first = postfix();
    if (!at(" | ")) return first;
    Json any = Json::array({first});
    while (eat(" | ")) any.push_back(postfix());
    return Json{{"anyOf", any}};
  }
  Json postfix() {
    Json t = term();
    if (eat("?")) return Json{{"anyOf", Json::array({t, Json{{"type", "null"}}})}};
    return t;
  }
  Json term() {
    if (eat("[")) {
      Json items = alternatives();
      expect("]");
      return Json{{"type", Json::array({"array", "null"})}, {"items", items}};
    }
    if (eat("(")) {
      Json inner = alternatives();
      expect(")");
      return inner;
    }
    if (eat("{")) {
      const std::size_t end = s_.find('}', pos_);
      if (end == std::string_view::npos) fail("unclosed {");
      const std::string id(s_.substr(pos_, end - pos_));
      pos_ = end + 1;
      if (!kinds_.count(id)) (void)keys::table(id);  // asserts that the table exists
      return Json{{"$ref", "#/$defs/" + id}};
    }
    if (eat("name->")) {
      return Json{{"type", Json::array({"object", "null"})},
                  {"propertyNames", {{"pattern", "^[A-Za-z0-9_-]+$"}}},
                  {"additionalProperties", term()}};
    }
    return primitive();
  }
  Json primitive() {
    std::size_t end = pos_;
    while (end < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[end])) || s_[end] == '_'))
      ++end;
    const std::string_view w = s_.substr(pos_, end - pos_);
    pos_ = end;
    if (w == "number" || w == "integer" || w == "boolean" || w == "null") return {{"type", w}};
    if (w == "text") return {{"type", "string"}};
    if (w == "any") return Json::object();
    if (w == "vec3") {
      return {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", 3}, {"maxItems", 3}};
    }
    if (w == "word") {
      if (key_.allowed.empty()) fail("word without allowed words");
      Json e = Json::array();
      for (std::string_view a : key_.allowed) e.push_back(a);
      return e.size() == 1 ? Json{{"const", e[0]}} : Json{{"enum", e}};
    }
    fail("unknown form '" + std::string(w) + "'");
  }
  bool at(std::string_view t) const { return s_.substr(pos_, t.size()) == t; }
  bool eat(std::string_view t) {
    if (!at(t)) return false;
    pos_ += t.size();
    return true;
  }
  void expect(std::string_view t) {
    if (!eat(t)) fail("expected '" + std::string(t) + "'");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::logic_error("key '" + std::string(key_.name) + "', value form '" + std::string(s_) +
                           "' at " + std::to_string(pos_) + ": " + what);
  }

  const Key& key_;
  std::string_view s_;
  const std::set<std::string, std::less<>>& kinds_;
  std::size_t pos_ = 0;
};

std::string described(const Key& k) {
  std::string d(k.description);
  if (!k.unit.empty()) d += " (" + std::string(k.unit) + ")";
  return d;
}

/// A closed object schema with the table's keys.
Json object_schema(const Table& t, const std::set<std::string, std::less<>>& kinds) {
  Json props = Json::object();
  Json required = Json::array();
  for (const Key& k : t.keys) {
    Json p = FormParser(k, kinds).parse();
    p["description"] = described(k);
    props[std::string(k.name)] = p;
    if (k.required) required.push_back(k.name);
  }
  Json j{{"type", "object"}, {"description", t.description}, {"properties", props}};
  if (!required.empty()) j["required"] = required;
  j["additionalProperties"] = false;
  return j;
}

/// One of the typed tables "<kind>.<type>", chosen by their type key.
Json typed_schema(std::string_view kind) {
  Json types = Json::array();
  Json cases = Json::array();
  std::string type_key;
  for (const Table& t : keys::tables()) {
    if (t.type_key.empty() || t.id.substr(0, t.id.find('.')) != kind) continue;
    type_key = std::string(t.type_key);
    const std::string type(t.id.substr(t.id.find('.') + 1));
    types.push_back(type);
    cases.push_back(
        {{"if", {{"properties", {{type_key, {{"const", type}}}}}, {"required", {type_key}}}},
         {"then", {{"$ref", "#/$defs/" + std::string(t.id)}}}});
  }
  return {{"type", "object"},
          {"description", "one of the " + std::string(kind) + " types, chosen by " + type_key},
          {"required", {type_key}},
          {"properties", {{type_key, {{"enum", types}}}}},
          {"allOf", cases}};
}

}  // namespace

nlohmann::ordered_json case_schema() {
  const auto kinds = typed_kinds();
  const Table& top = keys::table("case");
  Json root{
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"$comment", "Generated by tmdfe_case_schema from study/case/case_keys.cpp; do not edit."},
      {"title", "tmdfe case file"}};
  const Json top_schema = object_schema(top, kinds);
  for (const auto& [k, v] : top_schema.items()) root[k] = v;
  Json defs = Json::object();
  for (const Table& t : keys::tables()) {
    if (t.id == "case") continue;
    if (!t.type_key.empty()) {
      const std::string kind(t.id.substr(0, t.id.find('.')));
      if (!defs.contains(kind)) defs[kind] = typed_schema(kind);
    }
    defs[std::string(t.id)] = object_schema(t, kinds);
  }
  root["$defs"] = defs;
  return root;
}

}  // namespace tmdfe::study::schema
