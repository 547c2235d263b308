#include "study/results/result_json.h"

#include <cmath>
#include <sstream>

#include "common/error.h"

namespace tmdfe::study::detail {

namespace {

using nlohmann::json;

/// The timings under `j` (which loses them), or null when it holds none.
json take_timings(json& j) {
  if (j.is_object()) {
    json out = json::object();
    for (auto it = j.begin(); it != j.end();) {
      if (is_timing_key(it.key())) {
        out[it.key()] = std::move(it.value());
        it = j.erase(it);
        continue;
      }
      json inner = take_timings(it.value());
      if (!inner.is_null()) out[it.key()] = std::move(inner);
      ++it;
    }
    return out.empty() ? json() : out;
  }
  if (j.is_array()) {
    json out = json::array();
    bool any = false;
    for (json& e : j) {
      out.push_back(take_timings(e));
      any = any || !out.back().is_null();
    }
    return any ? out : json();
  }
  return json();
}

/// The path of the first non-finite number under `j` ("" if none), its value in `value`;
/// `path` leads to `j`.
std::string first_non_finite(const json& j, const std::string& path, double& value) {
  if (j.is_number_float()) {
    value = j.get<double>();
    return std::isfinite(value) ? "" : path;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p =
          first_non_finite(it.value(), path.empty() ? it.key() : path + "." + it.key(), value);
      if (!p.empty()) return p;
    }
  }
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string p = first_non_finite(j[i], path + "[" + std::to_string(i) + "]", value);
      if (!p.empty()) return p;
    }
  }
  return "";
}

}  // namespace

bool is_timing_key(const std::string& key) {
  return key == "speedup" || key.find("seconds") != std::string::npos;
}

json split_timings(json& results) {
  json t = take_timings(results);
  return t.is_null() ? json::object() : t;
}

void check_finite(const json& results) {
  double value = 0;
  const std::string path = first_non_finite(results, "", value);
  if (path.empty()) return;
  std::ostringstream v;
  v << value;
  throw NumericalError("results.json: " + path + " is " + v.str() +
                       "; every result must be a finite number (no result files written)");
}

}  // namespace tmdfe::study::detail
