/// \file results.json entries and CSV files of Campbell analyses (docs/results.md).
#include "study/results/write_campbell.h"

#include <fstream>

#include "common/format.h"

namespace tmdfe::study::detail {

namespace {

using nlohmann::json;

json whirl_json(const std::vector<int>& whirl) {
  json out = json::array();
  for (int w : whirl) out.push_back(whirl_name(w));
  return out;
}

json campbell_json(const CampbellRun& r) {
  json curves = json::array();
  for (std::size_t i = 0; i < r.curves.size(); ++i) {
    const CampbellCurve& c = r.curves[i];
    curves.push_back({{"mode", i + 1},
                      {"frequency_hz", c.frequency_hz},
                      {"damping_ratio", c.damping_ratio},
                      {"whirl", whirl_json(c.whirl)},
                      {"min_tracking_mac", c.min_tracking_mac}});
  }
  json critical = json::array();
  for (const CriticalSpeed& x : r.critical_speeds) {
    critical.push_back({{"order", x.order},
                        {"mode", x.mode + 1},
                        {"speed_hz", x.speed_hz},
                        {"speed_rpm", 60.0 * x.speed_hz},
                        {"frequency_hz", x.frequency_hz},
                        {"damping_ratio", x.damping_ratio},
                        {"whirl", whirl_name(x.whirl)},
                        {"refined", x.refined}});
  }
  return {{"type", "campbell"},
          {"rotor_body", r.rotor_body},
          {"polar_inertia", r.polar_inertia},
          {"spin_axis", {r.axis.x(), r.axis.y(), r.axis.z()}},
          {"modes_used", r.modes_used},
          {"basis_frequencies_hz", r.basis_frequencies_hz},
          {"modal_damping", r.modal_damping},
          {"speeds_hz", r.speeds_hz},
          {"excitation_orders", r.orders},
          {"curves", curves},
          {"critical_speeds", critical},
          {"warnings", r.warnings},
          {"seconds", r.seconds}};
}

void write_csv(const std::string& path, const CampbellRun& r) {
  std::ofstream out(path);
  out.precision(10);
  out << "speed_hz";
  for (std::size_t i = 0; i < r.curves.size(); ++i) {
    const std::string l = "mode_" + std::to_string(i + 1);
    out << ',' << l << ".frequency_hz," << l << ".damping_ratio," << l << ".whirl";
  }
  for (double k : r.orders) out << ",order_" << format_number(k) << ".frequency_hz";
  out << '\n';
  for (std::size_t s = 0; s < r.speeds_hz.size(); ++s) {
    out << r.speeds_hz[s];
    for (const CampbellCurve& c : r.curves) {
      out << ',' << c.frequency_hz[s] << ',' << c.damping_ratio[s] << ',' << whirl_name(c.whirl[s]);
    }
    for (double k : r.orders) out << ',' << k * r.speeds_hz[s];
    out << '\n';
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace

void write_campbell_results(const std::vector<CampbellRun>& runs, AtomicOutput& out,
                            nlohmann::json& j, nlohmann::json& list,
                            std::vector<std::string>& names) {
  for (const CampbellRun& r : runs) {
    const std::string csv = r.name + "_campbell.csv";
    j[r.name] = campbell_json(r);
    j[r.name]["files"] = {{"campbell_csv", csv}};
    write_csv(out.path(csv).string(), r);
    names.push_back(csv);
    list.push_back({{"name", r.name}, {"type", "campbell"}});
  }
}

}  // namespace tmdfe::study::detail
