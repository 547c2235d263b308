// libFuzzer target: the time-history CSV reader (signal::parse_time_history_csv). The last
// byte picks the options: a time column "time_s" or a 1 kHz sample rate, every column or the
// two channels "a" and "b" (with scale factors), a comma or a semicolon. Only InputError may
// come out.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "common/error.h"
#include "signal/csv_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const unsigned mode = size > 0 ? data[size - 1] : 0;
  tmdfe::signal::CsvReadOptions options;
  if (mode & 1) {
    options.sample_rate = 1000;
  } else {
    options.time_column = "time_s";
  }
  if (mode & 2) options.channels = {{"a", 9.80665}, {"b", 1e-3}};
  if (mode & 4) options.delimiter = ';';
  if (mode & 8) options.min_samples = 2;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)tmdfe::signal::parse_time_history_csv(in, "fuzz.csv", options);
  } catch (const tmdfe::InputError&) {
  }
  return 0;
}
