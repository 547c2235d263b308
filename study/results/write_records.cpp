/// \file Simulated records as measurement CSV files.
#include "study/results/write_records.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace tmdfe::study {

void write_record_csv(const std::filesystem::path& p, const signal::TimeHistory& th) {
  std::FILE* f = std::fopen(p.c_str(), "w");
  if (!f) throw std::runtime_error("cannot create " + p.string());
  std::fputs("time_s", f);
  for (const std::string& n : th.names) std::fprintf(f, ",%s", n.c_str());
  std::fputc('\n', f);
  for (Index i = 0; i < th.n_samples(); ++i) {
    std::fprintf(f, "%.8g", th.start_time + static_cast<double>(i) / th.sample_rate);
    for (Index c = 0; c < th.n_channels(); ++c) std::fprintf(f, ",%.8g", th.samples(i, c));
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error writing " + p.string());
}

std::vector<std::filesystem::path> write_records(const std::vector<SimulateRun>& runs,
                                                 const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  // Every record to a temporary file next to its target, then all renamed: no partial set.
  std::vector<std::pair<fs::path, fs::path>> staged;
  try {
    for (const SimulateRun& run : runs) {
      const fs::path target =
          dir.empty() ? fs::path(run.file) : dir / fs::path(run.file).filename();
      if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
      const fs::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
      staged.emplace_back(tmp, target);
      write_record_csv(tmp, run.record);
    }
  } catch (...) {
    for (const auto& [tmp, target] : staged) {
      std::error_code ec;
      fs::remove(tmp, ec);
    }
    throw;
  }
  std::vector<fs::path> written;
  for (const auto& [tmp, target] : staged) {
    fs::rename(tmp, target);
    written.push_back(target);
  }
  return written;
}

}  // namespace tmdfe::study
