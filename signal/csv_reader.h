#pragma once
/// \file Measurement CSV files: time histories in (validated, with file:line:col errors),
/// time histories and spectra out.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "signal/spectrum.h"
#include "signal/time_history.h"

namespace tmdfe::signal {

/// One channel to read: its header name and the factor to SI (e.g. 9.80665 for g,
/// 1e-3 for mm/s, 1e-6 for µm).
struct CsvChannel {
  std::string column;
  double scale = 1.0;
};

/// How to read a file: a header row of column names, then one row of numbers per sample.
struct CsvReadOptions {
  /// Name of the time column (s). Empty: no time column, sample_rate is used.
  std::string time_column;
  double sample_rate = 0.0;  ///< Hz, used only without a time column
  /// Channels to read in this order; empty: every column except the time column, scale 1.
  std::vector<CsvChannel> channels;
  /// Uniform sampling: every step Δtᵢ must satisfy |Δtᵢ − Δt_med| ≤ tol·Δt_med (median step,
  /// so a skipped sample is reported on its own row). Default 1e-3 (0.1 %): loggers write
  /// time rounded to a few digits, a skipped sample is a 100 % deviation. The sample rate is
  /// then (N − 1)/(t_last − t_first).
  double time_step_tolerance = 1e-3;
  Index min_samples = 16;  ///< fewer samples per channel are an error
  char delimiter = ',';
};

/// Reads a CSV time history. Blank lines are skipped; a UTF-8 byte-order mark, CR-LF line ends
/// and double quotes around a field are accepted. Throws InputError
/// "file:line:col: column: value; expected rule" for: an empty file, an empty or duplicate
/// header name, an unknown column, a row with fewer fields than the header (missing field) or
/// more (extra field), an empty field followed by values later in that column (gap), a
/// selected column that ends before the others (mismatched lengths), a non-numeric or NaN/Inf
/// value, non-increasing or non-uniform time, too few samples, and without a time column a
/// sample rate that is not positive. Only the selected columns (and time) are parsed.
TimeHistory read_time_history_csv(const std::filesystem::path& file,
                                  const CsvReadOptions& options);

/// The same from a stream; file_name is used in messages.
TimeHistory parse_time_history_csv(std::istream& in, const std::string& file_name,
                                   const CsvReadOptions& options);

/// Writes "time_s,<names…>" then one row per sample (17 significant digits, so a file read
/// back reproduces the samples exactly).
void write_time_history_csv(std::ostream& out, const TimeHistory& th);
void write_time_history_csv(const std::filesystem::path& file, const TimeHistory& th);

/// Writes "frequency_hz" then per channel "<name>_abs,<name>_phase_rad,<name>_re,<name>_im".
void write_spectrum_csv(std::ostream& out, const Spectrum& spectrum);
void write_spectrum_csv(const std::filesystem::path& file, const Spectrum& spectrum);

/// Writes "frequency_hz" then per channel "<name><suffix>", e.g. suffix "_psd" (units²/Hz).
void write_power_spectrum_csv(std::ostream& out, const PowerSpectrum& spectrum,
                              const std::string& suffix);
void write_power_spectrum_csv(const std::filesystem::path& file, const PowerSpectrum& spectrum,
                              const std::string& suffix);

}  // namespace tmdfe::signal
