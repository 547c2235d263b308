/// \file CSV time-history reader (signal/csv_table.h splits the rows) and writers.
#include "signal/csv_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <optional>

#include "common/error.h"
#include "common/format.h"
#include "signal/csv_table.h"

namespace tmdfe::signal {

namespace {

std::string show(double v) { return format_number(v, 10); }

struct Reader {
  const std::string& file;
  [[noreturn]] void fail(int line, int col, const std::string& key, const std::string& what) {
    throw InputError(SourceLocation{file, line, col}, key, what);
  }
};

/// A parsed selected column: value per data row, or empty for an empty field.
struct Column {
  std::string name;
  size_t index = 0;  ///< position in the header
  double scale = 1.0;
  std::vector<std::optional<double>> values;
  std::vector<int> line, col;  ///< where each value came from
};

Column make_column(const std::string& name, size_t index, double scale) {
  Column c;
  c.name = name;
  c.index = index;
  c.scale = scale;
  return c;
}

double parse_number(Reader& r, const CsvField& f, int line, const std::string& key) {
  const char* b = f.text.data();
  const char* e = b + f.text.size();
  if (b != e && *b == '+') ++b;
  double v = 0.0;
  const auto res = std::from_chars(b, e, v);
  if (res.ec != std::errc() || res.ptr != e) {
    if (res.ec == std::errc::result_out_of_range) {
      r.fail(line, f.column, key, "'" + f.text + "'; expected a finite number (out of range)");
    }
    r.fail(line, f.column, key, "'" + f.text + "'; expected a number");
  }
  if (!std::isfinite(v)) r.fail(line, f.column, key, "'" + f.text + "'; expected a finite number");
  return v;
}

/// The first row: column names, none empty, none twice.
CsvRow read_header(CsvTableReader& rows, Reader& r) {
  CsvRow header;
  if (!rows.next(header)) {
    r.fail(1, 1, "header", "empty file; expected a header row of column names");
  }
  const std::vector<CsvField>& names = header.fields;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i].text.empty()) {
      r.fail(header.line, names[i].column, "header",
             "empty column name (column " + std::to_string(i + 1) + "); expected a name");
    }
    for (size_t j = 0; j < i; ++j) {
      if (names[j].text == names[i].text) {
        r.fail(header.line, names[i].column, "header",
               "'" + names[i].text + "' appears twice; expected unique column names");
      }
    }
  }
  return header;
}

size_t find_column(const CsvRow& header, const std::string& name, const std::string& key,
                   Reader& r) {
  std::vector<std::string> names;
  for (size_t i = 0; i < header.fields.size(); ++i) {
    if (header.fields[i].text == name) return i;
    names.push_back(header.fields[i].text);
  }
  r.fail(header.line, 1, key, "'" + name + "' not in the header; expected one of: " + join(names));
}

/// The columns to read: the time column first (when there is one), then the channels.
std::vector<Column> select_columns(const CsvRow& header, const CsvReadOptions& o, Reader& r) {
  std::vector<Column> cols;
  const bool has_time = !o.time_column.empty();
  if (has_time) {
    cols.push_back(
        make_column(o.time_column, find_column(header, o.time_column, "time_column", r), 1.0));
  }
  if (o.channels.empty()) {
    for (size_t i = 0; i < header.fields.size(); ++i) {
      if (!has_time || i != cols[0].index) {
        cols.push_back(make_column(header.fields[i].text, i, 1.0));
      }
    }
  } else {
    for (const CsvChannel& ch : o.channels) {
      if (!std::isfinite(ch.scale) || ch.scale == 0.0) {
        r.fail(header.line, 1, "channels." + ch.column + ".scale",
               show(ch.scale) + "; expected a finite non-zero factor to SI");
      }
      cols.push_back(
          make_column(ch.column, find_column(header, ch.column, "channels", r), ch.scale));
    }
  }
  if (cols.size() == (has_time ? 1u : 0u)) {
    r.fail(header.line, 1, "channels", "no channel column; expected at least one besides time");
  }
  return cols;
}

/// Parses the selected fields of every data row (one field per header column).
void read_values(CsvTableReader& rows, size_t n_header, std::vector<Column>& cols, Reader& r) {
  CsvRow row;
  while (rows.next(row)) {
    const std::vector<CsvField>& fields = row.fields;
    if (fields.size() < n_header) {
      r.fail(row.line, row.end_column, "row",
             "missing field: " + std::to_string(fields.size()) + " fields; expected " +
                 std::to_string(n_header) + " (one per header column)");
    }
    if (fields.size() > n_header) {
      r.fail(row.line, fields[n_header].column, "row",
             "extra field: " + std::to_string(fields.size()) + " fields; expected " +
                 std::to_string(n_header) + " (one per header column)");
    }
    for (Column& c : cols) {
      const CsvField& f = fields[c.index];
      c.values.push_back(f.text.empty() ? std::nullopt
                                        : std::optional(parse_number(r, f, row.line, c.name)));
      c.line.push_back(row.line);
      c.col.push_back(f.column);
    }
  }
}

/// The number of samples: a column ends at its first empty field (a value after that is a
/// gap), and every selected column must end at the same row.
Index common_length(const std::vector<Column>& cols, Reader& r) {
  std::vector<size_t> length(cols.size());
  for (size_t j = 0; j < cols.size(); ++j) {
    const Column& c = cols[j];
    size_t e = 0;
    while (e < c.values.size() && c.values[e]) ++e;
    for (size_t i = e; i < c.values.size(); ++i) {
      if (c.values[i]) {
        r.fail(c.line[e], c.col[e], c.name,
               "gap: empty field followed by values at line " + std::to_string(c.line[i]) +
                   "; expected a number in every row");
      }
    }
    length[j] = e;
  }
  for (size_t j = 1; j < cols.size(); ++j) {
    if (length[j] != length[0]) {
      const size_t s = length[j] < length[0] ? j : 0, l = (s == j) ? 0 : j;
      r.fail(cols[s].line[length[s]], cols[s].col[length[s]], cols[s].name,
             "mismatched lengths: " + std::to_string(length[s]) + " samples while '" +
                 cols[l].name + "' has " + std::to_string(length[l]) +
                 "; expected every selected column to have the same length");
    }
  }
  return static_cast<Index>(length[0]);
}

/// Sample rate and start time from the first n values of the time column, which must increase
/// strictly and uniformly (within o.time_step_tolerance of the median step).
void read_time_axis(const Column& t, Index n, const CsvReadOptions& o, Reader& r, TimeHistory& th) {
  for (Index i = 1; i < n; ++i) {
    if (!(*t.values[i] > *t.values[i - 1])) {
      r.fail(t.line[i], t.col[i], t.name,
             show(*t.values[i]) + " s after " + show(*t.values[i - 1]) +
                 " s; expected strictly increasing time");
    }
  }
  // Reference step: the median, so one skipped sample is blamed on its own row.
  std::vector<double> steps;
  for (Index i = 1; i < n; ++i) steps.push_back(*t.values[i] - *t.values[i - 1]);
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (Index i = 1; i < n; ++i) {
    if (std::abs(steps[i - 1] - median) > o.time_step_tolerance * median) {
      r.fail(t.line[i], t.col[i], t.name,
             "time step " + show(steps[i - 1]) + " s against the median step " + show(median) +
                 " s; expected uniform sampling within a relative " + show(o.time_step_tolerance) +
                 " (time_step_tolerance)");
    }
  }
  const double dt = (*t.values[n - 1] - *t.values[0]) / (n - 1);
  th.sample_rate = 1.0 / dt;
  th.start_time = *t.values[0];
}

}  // namespace

TimeHistory parse_time_history_csv(std::istream& in, const std::string& file_name,
                                   const CsvReadOptions& o) {
  Reader r{file_name};
  CsvTableReader rows(in, {.delimiter = o.delimiter});
  const CsvRow header = read_header(rows, r);
  std::vector<Column> cols = select_columns(header, o, r);
  read_values(rows, header.fields.size(), cols, r);
  const Index n = common_length(cols, r);
  if (n < o.min_samples) {
    const int at = n > 0 ? cols[0].line[n - 1] : header.line;
    r.fail(at, 1, "record", std::to_string(n) + " samples; expected at least " +
                                std::to_string(o.min_samples) + " (min_samples)");
  }

  TimeHistory th;
  const size_t first_channel = o.time_column.empty() ? 0 : 1;
  if (first_channel == 1) {
    read_time_axis(cols[0], n, o, r, th);
  } else {
    if (!(o.sample_rate > 0.0) || !std::isfinite(o.sample_rate)) {
      r.fail(header.line, 1, "sample_rate",
             show(o.sample_rate) + " Hz; expected a positive sample rate (no time column)");
    }
    th.sample_rate = o.sample_rate;
  }
  th.samples.resize(n, static_cast<Index>(cols.size() - first_channel));
  for (size_t j = first_channel; j < cols.size(); ++j) {
    th.names.push_back(cols[j].name);
    for (Index i = 0; i < n; ++i) {
      th.samples(i, static_cast<Index>(j - first_channel)) = *cols[j].values[i] * cols[j].scale;
    }
  }
  return th;
}

Index TimeHistory::channel(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Index>(i);
  }
  throw InputError("channel '" + name + "' not in the record; expected one of: " + join(names));
}

TimeHistory read_time_history_csv(const std::filesystem::path& file, const CsvReadOptions& o) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(SourceLocation{file.string()}, "file", "is a directory; expected a CSV file");
  }
  std::ifstream in(file);
  if (!in) {
    throw InputError(SourceLocation{file.string()}, "file",
                     std::string("cannot open for reading (") + std::strerror(errno) + ")");
  }
  return parse_time_history_csv(in, file.string(), o);
}

namespace {

template <class Write>
void to_file(const std::filesystem::path& file, Write write) {
  std::ofstream out(file);
  if (!out) throw InputError(SourceLocation{file.string()}, "file", "cannot open for writing");
  write(out);
  out.close();
  if (!out) throw InputError(SourceLocation{file.string()}, "file", "write failed");
}

}  // namespace

void write_time_history_csv(std::ostream& out, const TimeHistory& th) {
  out << "time_s";
  for (const std::string& name : th.names) out << ',' << name;
  out << '\n' << std::setprecision(17);
  for (Index i = 0; i < th.n_samples(); ++i) {
    out << th.start_time + i / th.sample_rate;
    for (Index c = 0; c < th.n_channels(); ++c) out << ',' << th.samples(i, c);
    out << '\n';
  }
}

void write_time_history_csv(const std::filesystem::path& file, const TimeHistory& th) {
  to_file(file, [&](std::ostream& out) { write_time_history_csv(out, th); });
}

void write_spectrum_csv(std::ostream& out, const Spectrum& s) {
  out << "frequency_hz";
  for (const std::string& n : s.names) {
    out << ',' << n << "_abs," << n << "_phase_rad," << n << "_re," << n << "_im";
  }
  out << '\n' << std::setprecision(17);
  for (Index k = 0; k < s.n_lines(); ++k) {
    out << s.frequency[k];
    for (Index c = 0; c < s.values.cols(); ++c) {
      const Complex v = s.values(k, c);
      out << ',' << std::abs(v) << ',' << std::arg(v) << ',' << v.real() << ',' << v.imag();
    }
    out << '\n';
  }
}

void write_spectrum_csv(const std::filesystem::path& file, const Spectrum& s) {
  to_file(file, [&](std::ostream& out) { write_spectrum_csv(out, s); });
}

void write_power_spectrum_csv(std::ostream& out, const PowerSpectrum& s,
                              const std::string& suffix) {
  out << "frequency_hz";
  for (const std::string& n : s.names) out << ',' << n << suffix;
  out << '\n' << std::setprecision(17);
  for (Index k = 0; k < s.n_lines(); ++k) {
    out << s.frequency[k];
    for (Index c = 0; c < s.values.cols(); ++c) out << ',' << s.values(k, c);
    out << '\n';
  }
}

void write_power_spectrum_csv(const std::filesystem::path& file, const PowerSpectrum& s,
                              const std::string& suffix) {
  to_file(file, [&](std::ostream& out) { write_power_spectrum_csv(out, s, suffix); });
}

}  // namespace tmdfe::signal
