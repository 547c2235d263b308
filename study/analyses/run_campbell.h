#pragma once
/// \file The Campbell analysis: the complex modes of the modally reduced system over the spin
/// speed of one rotor (solver::ComplexModeSolver), tracked from speed to speed by MAC, their
/// whirl, and the critical speeds where they cross the excitation-order lines.
#include <string>
#include <vector>

#include "study/build/system.h"

namespace tmdfe::study {

/// One tracked mode over the speeds of the analysis.
struct CampbellCurve {
  std::vector<double> frequency_hz;   ///< damped natural frequency per speed
  std::vector<double> damping_ratio;  ///< per speed
  std::vector<int> whirl;             ///< per speed: +1 forward, −1 backward, 0 none (at rest)
  double min_tracking_mac = 1;        ///< smallest MAC of a step (solver::track_modes)
};

/// A speed where a tracked mode's frequency equals order × speed.
struct CriticalSpeed {
  double order = 1;
  int mode = 0;  ///< curve index (0-based)
  double speed_hz = 0;
  double frequency_hz = 0;  ///< = order·speed_hz
  double damping_ratio = 0;
  int whirl = 0;         ///< +1 forward, −1 backward, 0 none
  bool refined = false;  ///< solved to rounding level (else interpolated between speeds)
};

struct CampbellRun {
  std::string name;
  std::string rotor_body;
  double polar_inertia = 0;                  ///< kg·m²
  Vec3 axis = Vec3::UnitZ();                 ///< spin axis (unit)
  int modes_used = 0;                        ///< modes of the modal basis
  std::vector<double> basis_frequencies_hz;  ///< their undamped frequencies at rest
  double modal_damping = 0;
  std::vector<double> speeds_hz;
  std::vector<double> orders;                  ///< excitation orders
  std::vector<CampbellCurve> curves;           ///< in frequency order at the first speed
  std::vector<CriticalSpeed> critical_speeds;  ///< by increasing speed
  std::vector<std::string> warnings;
  double seconds = 0;
};

/// Runs one Campbell analysis: the modal basis as a modal analysis finds it (same checks),
/// the gyroscopic matrix of the rotor of the analysis' rotor body alone (other rotors stand
/// still), whirl judged on that body's motion normal to the spin axis. Throws NumericalError
/// (eigensolver, a mode becoming overdamped) or InputError (a mechanism, a band without modes).
CampbellRun run_campbell(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log);

/// "forward", "backward" or "none".
const char* whirl_name(int whirl);

}  // namespace tmdfe::study
