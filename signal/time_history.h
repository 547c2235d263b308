#pragma once
/// \file Sampled multi-channel records: the plain data of signal/.
#include <string>
#include <vector>

#include "common/types.h"

namespace tmdfe::signal {

using ComplexVector = Eigen::VectorXcd;
using ComplexMatrix = Eigen::MatrixXcd;

/// Uniformly sampled channels: sample i of channel c was taken at t = start_time + i/sample_rate.
struct TimeHistory {
  double sample_rate = 0.0;  ///< Hz
  double start_time = 0.0;   ///< s, time of the first sample
  std::vector<std::string> names;  ///< one per channel
  Matrix samples;                  ///< n_samples × n_channels, SI units of the quantity
  Index n_samples() const { return static_cast<Index>(samples.rows()); }
  Index n_channels() const { return static_cast<Index>(samples.cols()); }
  double duration() const { return n_samples() / sample_rate; }  ///< s, N/fs
  /// Column of the channel called name; throws InputError listing the names if absent.
  Index channel(const std::string& name) const;
};

}  // namespace tmdfe::signal
