#include "study/case/read_case_yaml.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>

#include "common/format.h"

namespace tmdfe::study::detail {

namespace {

/// Candidates of known_list are ordered by edit distance up to this; farther ones keep their
/// order after the closer ones.
constexpr std::size_t kOrderLimit = 16;

/// Below this length a direction counts as zero.
constexpr double kTinyLength = 1e-9;

SourceLocation location(const std::string& file, const YAML::Mark& m) {
  if (m.is_null() || m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string sized_list(std::initializer_list<std::size_t> sizes) {
  std::string out;
  std::size_t i = 0;
  for (std::size_t s : sizes) {
    if (i > 0) out += (i + 1 == sizes.size()) ? " or " : ", ";
    out += std::to_string(s);
    ++i;
  }
  return out;
}

/// " (unit)", or "" for a dimensionless value.
std::string in_parentheses(std::string_view unit) {
  return unit.empty() ? std::string() : " (" + std::string(unit) + ")";
}

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool is_quoted(const Field& f) { return f.is_scalar() && f.node().Tag() == "!"; }

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

bool parse_number(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

Field::Field(const std::string& file, YAML::Node node, std::string path, SourceLocation where)
    : file_(&file), node_(std::move(node)), path_(std::move(path)), where_(std::move(where)) {}

Field Field::root(const std::string& file, const YAML::Node& node) {
  SourceLocation where = location(file, node.Mark());
  if (where.line == 0) where = {file, 1, 1};
  return Field(file, node, "", where);
}

std::string Field::shown() const {
  if (is_null()) return "no value";
  if (is_list()) return "a list of " + std::to_string(node_.size());
  if (is_map()) return "a mapping";
  double v = 0;
  if (node_.Tag() != "!" && parse_number(node_.Scalar(), v)) return node_.Scalar();
  return std::string("'").append(node_.Scalar()).append("'");
}

std::vector<Field> Field::items(std::string_view what) const {
  if (!is_list()) fail_expected(std::string(what));
  std::vector<Field> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    SourceLocation w = location(*file_, item.Mark());
    if (w.line == 0 || item.IsNull()) w = where_;
    out.emplace_back(*file_, item, path_ + "[" + std::to_string(i) + "]", w);
  }
  return out;
}

void Field::fail(const std::string& what) const {
  if (path_.empty()) throw InputError(where_.str() + ": " + what);
  throw InputError(where_, path_, what);
}

void Field::fail_expected(const std::string& rule) const { fail(shown() + "; expected " + rule); }

Field Field::child(const std::string& key, const YAML::Node& key_node,
                   const YAML::Node& value) const {
  SourceLocation w = location(*file_, value.Mark());
  // An empty value's mark points past it (at the next token): use the key's position.
  if (w.line == 0 || value.IsNull()) w = location(*file_, key_node.Mark());
  if (w.line == 0) w = where_;
  return Field(*file_, value, path_.empty() ? key : path_ + "." + key, w);
}

MapField::MapField(const Field& f, std::string_view what, bool null_is_empty) : field_(f) {
  if (null_is_empty && f.is_null()) return;
  if (!f.is_map()) f.fail_expected(std::string(what));
  for (const auto& kv : f.node()) {
    const YAML::Node k = kv.first;
    const SourceLocation kw = location(f.file(), k.Mark());
    const Field key_field(f.file(), k, f.path(), kw.line ? kw : f.where());
    if (!k.IsScalar()) key_field.fail("a key that is " + key_field.shown() + "; expected a name");
    const std::string key = k.Scalar();
    for (const Entry& e : entries_) {
      if (e.key == key) {
        Field(f.file(), k, path_of(key), key_field.where())
            .fail("duplicate key (first given at line " + std::to_string(e.key_where.line) + ")");
      }
    }
    entries_.push_back({key, key_field.where(), f.child(key, k, kv.second)});
  }
}

void MapField::allow_only(std::initializer_list<std::string_view> keys) const {
  allow_only(std::vector<std::string>(keys.begin(), keys.end()));
}

void MapField::allow_only(const std::vector<std::string>& keys, std::string_view qualifier) const {
  for (const Entry& e : entries_) {
    if (std::find(keys.begin(), keys.end(), e.key) != keys.end()) continue;
    Field(field_.file(), YAML::Node(), path_of(e.key), e.key_where)
        .fail("unknown key" + std::string(qualifier) + "; allowed keys: " + join(keys) + "." +
              did_you_mean(e.key, keys));
  }
}

std::optional<Field> MapField::find(std::string_view key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return e.value;
  }
  return std::nullopt;
}

Field MapField::require(std::string_view key) const {
  if (auto f = find(key)) return *f;
  Field(field_.file(), YAML::Node(), path_of(key), field_.where()).fail("required key is missing");
}

Field MapField::key(const Entry& e) const {
  return Field(field_.file(), YAML::Node(), path_of(e.key), e.key_where);
}

std::string MapField::path_of(std::string_view key) const {
  return field_.path().empty() ? std::string(key) : field_.path() + "." + std::string(key);
}

void allow_only_for_type(const MapField& m, const std::string& type, const KeysByType& keys) {
  const std::vector<std::string>* mine = nullptr;
  for (const auto& [t, k] : keys) mine = t == type ? &k : mine;
  TMDFE_ASSERT(mine != nullptr);
  for (const MapField::Entry& e : m.entries()) {
    if (contains(*mine, e.key)) continue;
    for (const auto& [t, k] : keys) {
      // Every earlier key is allowed, so this one is the first that allow_only reports.
      if (t != type && contains(k, e.key)) {
        m.allow_only(*mine, " for type " + type + " (a key of type " + t + ")");
      }
    }
    m.allow_only(*mine);
  }
}

double magnitude_limit(std::string_view unit) {
  static const std::pair<std::string_view, double> kLimits[] = {
      {"Hz", 1e6},       {"Pa", 1e13},    {"kg", 1e9},       {"kg*m^2", 1e12},
      {"kg/m^3", 1e5},   {"m", 1e5},      {"m^2", 1e2},      {"m^4", 1e4},
      {"N", 1e12},       {"kg*m", 1e6},   {"1/s", 1e4},      {"s", 1e7},
      {"m/s^2", 1e4},    {"N^2/Hz", 1e24}, {"deg", 1e6},     {"N/m", 1e15},
      {"N s/m", 1e12},   {"N*s/m", 1e12}, {"N/m, N*m/rad", 1e15},
      {"N*s/m, N*m*s/rad", 1e12}};
  for (const auto& [u, limit] : kLimits) {
    if (u == unit) return limit;
  }
  return 1e15;
}

namespace {

/// A finite number, whatever its magnitude.
double any_number(const Field& f, std::string_view unit) {
  const std::string expected = "a number" + in_parentheses(unit);
  if (!f.is_scalar()) f.fail_expected(expected);
  if (is_quoted(f)) f.fail(f.shown() + " is quoted text; expected " + expected);
  double v = 0;
  if (!parse_number(f.node().Scalar(), v)) f.fail_expected(expected);
  return v;
}

}  // namespace

double number(const Field& f, std::string_view unit) {
  const double v = any_number(f, unit);
  const double limit = magnitude_limit(unit);
  if (!(std::abs(v) <= limit)) {
    f.fail_expected("a magnitude of at most " + fmt(limit) + in_parentheses(unit.empty() ? "-" : unit) +
                    ": the plausible limit of a value in " +
                    (unit.empty() ? std::string("no unit") : std::string(unit)) +
                    " (docs/case-format.md, Plausibility ranges)");
  }
  return v;
}

double plausible(const Field& f, std::string_view symbol, std::string_view unit,
                 const Plausible& range) {
  const double v = any_number(f, unit);
  // The sign rule first, as positive() and non_negative() word it.
  if (range.min > 0 && !(v > 0)) f.fail_expected(std::string(symbol) + " > 0" + in_parentheses(unit));
  if (range.min == 0 && !(v >= 0)) f.fail_expected(std::string(symbol) + " >= 0" + in_parentheses(unit));
  if (!(v >= range.min && v <= range.max)) {
    f.fail_expected(fmt(range.min) + " <= " + std::string(symbol) + " <= " + fmt(range.max) +
                    in_parentheses(unit) + ": the plausible range of a " + range.what +
                    " (docs/case-format.md, Plausibility ranges)");
  }
  return v;
}

double positive(const Field& f, std::string_view symbol, std::string_view unit) {
  const double v = number(f, unit);
  if (!(v > 0)) f.fail_expected(std::string(symbol) + " > 0" + in_parentheses(unit));
  return v;
}

double non_negative(const Field& f, std::string_view symbol, std::string_view unit) {
  const double v = number(f, unit);
  if (!(v >= 0)) f.fail_expected(std::string(symbol) + " >= 0" + in_parentheses(unit));
  return v;
}

int integer(const Field& f) {
  if (!f.is_scalar()) f.fail_expected("an integer");
  if (is_quoted(f)) f.fail(f.shown() + " is quoted text; expected an integer");
  std::string_view s = f.node().Scalar();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) {
    f.fail_expected("an integer");
  }
  return v;
}

bool boolean(const Field& f) {
  if (f.is_scalar() && !is_quoted(f)) {
    const std::string& s = f.node().Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  f.fail_expected("true or false");
}

std::string text(const Field& f, std::string_view what) {
  if (!f.is_scalar()) f.fail_expected(std::string(what));
  return f.node().Scalar();
}

std::vector<double> numbers(const Field& f, std::initializer_list<std::size_t> sizes,
                            std::string_view what, std::string_view unit) {
  const std::string expected = std::string(what) + " (" + sized_list(sizes) + " numbers" +
                               (unit.empty() ? "" : ", " + std::string(unit)) + ")";
  if (!f.is_list() || std::find(sizes.begin(), sizes.end(), f.node().size()) == sizes.end()) {
    f.fail_expected(expected);
  }
  std::vector<double> out;
  for (const Field& item : f.items(expected)) out.push_back(number(item, unit));
  return out;
}

Vec3 vec3(const Field& f, std::string_view what, std::string_view unit) {
  const std::vector<double> v = numbers(f, {3}, what, unit);
  return Vec3(v[0], v[1], v[2]);
}

Vec3 direction(const Field& f, std::string_view what) {
  const Vec3 v = vec3(f, what, "");
  if (v.norm() < kTinyLength) f.fail(fmt(v) + "; expected a non-zero direction");
  return v;
}

std::string reference(const Field& f, const std::vector<std::string>& known,
                      std::string_view what) {
  const std::string name = text(f, "a " + std::string(what) + " name");
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    f.fail("'" + name + "' is not a known " + std::string(what) +
           known_list(name, known, "known", "the case defines no " + std::string(what) + "s"));
  }
  return name;
}

bool is_valid_name(std::string_view s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

void check_name(const Field& f, const std::string& name, std::string_view what) {
  if (!is_valid_name(name)) {
    f.fail("'" + name + "' is not a valid " + std::string(what) +
           " name; expected letters, digits, '_' and '-' only (a '.' separates a body from "
           "its point)");
  }
  if (name == "ground") {
    f.fail(
        "'ground' is reserved (it means the fixed ground in mounts.between); choose "
        "another " +
        std::string(what) + " name");
  }
}

std::string fmt(double v) { return format_number(v); }

std::string fmt(const Vec3& v) {
  std::string out = "[";
  out.append(fmt(v.x())).append(", ").append(fmt(v.y())).append(", ").append(fmt(v.z()));
  return out.append("]");
}

std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit) {
  // Only the band |i − j| ≤ limit of the table can hold a value ≤ limit (Ukkonen 1985), so
  // the cost is O(min(|a|, |b|)·limit) in three rows, whatever the lengths: a 20 000-character
  // name costs microseconds, not gigabytes.
  const std::size_t n = a.size(), m = b.size();
  const std::size_t over = limit + 1;
  if ((n > m ? n - m : m - n) > limit) return over;
  std::vector<std::size_t> prev2(m + 1, over), prev(m + 1, over), row(m + 1, over);
  for (std::size_t j = 0; j <= std::min(m, limit); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    const std::size_t lo = i > limit ? i - limit : 1, hi = std::min(m, i + limit);
    // Only the band and the cell on each side of it are read (from this row and the next
    // two): the rest of the row keeps whatever an older row left there.
    row[lo - 1] = lo == 1 && i <= limit ? i : over;
    if (hi < m) row[hi + 1] = over;
    std::size_t best = lo == 1 ? row[0] : over;
    for (std::size_t j = lo; j <= hi; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      std::size_t d = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        d = std::min(d, prev2[j - 2] + 1);  // transposition
      }
      row[j] = std::min(d, over);
      best = std::min(best, row[j]);
    }
    if (best > limit) return over;  // every path through this row already costs more
    std::swap(prev2, prev);
    std::swap(prev, row);
  }
  return std::min(prev[m], over);
}

std::string did_you_mean(std::string_view wanted, const std::vector<std::string>& candidates) {
  // A near miss is closer than every other candidate ("m3" among m1, m2 suggests nothing):
  // at most 2 edits for words of 5 or more characters, 1 for 3 or 4, only a change of case
  // for shorter ones; failing that, the one candidate that extends the word ("band" →
  // "band_hz") or that the word extends.
  const std::size_t limit = wanted.size() >= 5 ? 2 : wanted.size() >= 3 ? 1 : 0;
  const std::string* best = nullptr;
  std::size_t best_d = limit + 1;
  bool unique = false;
  for (const std::string& c : candidates) {
    if (c == wanted) continue;
    const std::size_t d = edit_distance(wanted, c, limit);
    if (d < best_d) {
      best = &c, best_d = d, unique = true;
    } else if (d == best_d) {
      unique = false;
    }
  }
  if (!best && wanted.size() >= 3) {
    const auto starts = [](std::string_view s, std::string_view prefix) {
      return s.size() > prefix.size() && edit_distance(s.substr(0, prefix.size()), prefix, 0) == 0;
    };
    for (const std::string& c : candidates) {
      if (starts(c, wanted) || (c.size() >= 3 && starts(wanted, c))) {
        unique = best == nullptr;
        best = &c;
      }
    }
  }
  return best && unique ? " Did you mean '" + *best + "'?" : "";
}

std::string known_list(std::string_view wanted, const std::vector<std::string>& candidates,
                       std::string_view label, std::string_view none) {
  if (candidates.empty()) return "; " + std::string(none);
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::size_t> dist(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i)
    dist[i] = edit_distance(wanted, candidates[i], kOrderLimit);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return dist[a] < dist[b]; });
  constexpr std::size_t kShown = 10;
  std::vector<std::string> shown;
  for (std::size_t i = 0; i < std::min(kShown, order.size()); ++i) {
    shown.push_back(candidates[order[i]]);
  }
  std::string out = "; " + std::string(label) + ": " + join(shown);
  if (order.size() > kShown) out += ", ... (" + std::to_string(order.size() - kShown) + " more)";
  const std::string hint = did_you_mean(wanted, candidates);
  return hint.empty() ? out : out + "." + hint;
}

std::size_t choice(const Field& f, const std::vector<std::string>& words, std::string_view what) {
  const std::string s = text(f, what);
  const auto it = std::find(words.begin(), words.end(), s);
  if (it == words.end()) {
    std::string list;
    for (const std::string& w : words) list += (list.empty() ? "" : ", ") + w;
    f.fail("'" + s + "'; expected one of: " + list + "." + did_you_mean(s, words));
  }
  return static_cast<std::size_t>(it - words.begin());
}

}  // namespace tmdfe::study::detail
