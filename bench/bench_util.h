#pragma once
// Wall clock and peak resident memory for the benchmark programs.
#include <sys/resource.h>

#include <chrono>

namespace tmdfe::bench {

inline double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// Peak resident set size of this process (MiB); Linux reports ru_maxrss in KiB.
inline double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

}  // namespace tmdfe::bench
