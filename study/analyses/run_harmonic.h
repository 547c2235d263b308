#pragma once
/// \file Harmonic (frequency-response) analyses of a case: loads → D(ω) q = f over a
/// frequency grid (solver::HarmonicDriver chooses the direct or the modal method), and
/// the requested outputs.
#include <string>
#include <utility>
#include <vector>

#include "study/build/system.h"

namespace tmdfe::study {

/// One output channel: a point's motion in one global direction.
struct HarmonicChannel {
  std::string point;
  int direction = 0;  ///< 0..5 = x y z rx ry rz
  OutputDef::Quantity quantity = OutputDef::Quantity::displacement;
  std::vector<Complex> values;  ///< per frequency, in m, m/s, m/s² (rad, rad/s, rad/s²)
  double rms_band = -1;         ///< RMS of |value| over the rms band (−1: not requested)
  double peak = 0, peak_hz = 0;
  bool relative = false;  ///< motion relative to the base's rigid motion (base_motion loads)
};

struct OdsShape {
  double frequency_hz = 0;
  Eigen::VectorXcd u_full;  ///< all 6·n_nodes DOFs (complex displacement phasors)
};

/// A complex mode of the modally reduced damped (and spinning) system.
struct DampedMode {
  double frequency_hz = 0;  ///< damped natural frequency
  double damping_ratio = 0;
  int whirl = 0;            ///< +1 forward, −1 backward, 0 none (only with a spinning rotor)
};

struct HarmonicRun {
  std::string name;
  std::string method;          ///< "direct" or "modal"
  std::string method_reason;   ///< why this method (and the accuracy check of the modal one)
  int modes_used = 0;
  bool static_correction = false;  ///< truncated modes represented (augmentation or correction)
  int augmentation_vectors = 0;    ///< static-residual vectors added to the modal basis
  double modal_check_error = -1;  ///< max relative error vs direct at check points (auto)
  double spin_hz = 0;
  std::vector<double> frequencies_hz;
  std::vector<double> include_hz;  ///< the case's `include` frequencies (on the grid exactly)
  std::vector<HarmonicChannel> channels;
  std::vector<OdsShape> ods;
  std::vector<DampedMode> damped_modes;  ///< when modes were computed (modal method or grid)
  /// Self-check: the backward error of the method's solution (frequency_hz, value) at the
  /// first, middle and last grid frequency, its tolerance and a warning per value above it.
  std::vector<std::pair<double, double>> backward_errors;
  double backward_error_tolerance = 0;
  std::vector<std::string> warnings;
  double seconds = 0;
};

/// Runs one harmonic analysis. Throws NumericalError on a singular D(ω) or a failed modal
/// solve (the message names the frequency).
HarmonicRun run_harmonic(const Case& c, const AnalysisDef& a, const BuiltModel& m,
                         const System& s, const Log& log);

/// Unit direction names "x" "y" "z" "rx" "ry" "rz".
const char* direction_name(int d);

}  // namespace tmdfe::study
