/// \file CSV time-history reader and writers. Hand-written: no Debian-packaged C++ CSV library
/// reports line and column of each field, which the error messages need.
#include "signal/csv_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "common/error.h"

namespace tmdfe::signal {

namespace {

struct Field {
  std::string text;  ///< trimmed, quotes removed
  int column = 0;    ///< 1-based character column of the field's start
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

/// Splits one line at the delimiter, outside double quotes.
std::vector<Field> split(const std::string& line, char delim) {
  std::vector<Field> fields;
  std::string cur;
  int start = 1;
  bool quoted = false;
  for (size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || (line[i] == delim && !quoted)) {
      std::string t = trim(cur);
      if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
      fields.push_back({trim(t), start});
      cur.clear();
      start = static_cast<int>(i) + 2;
      continue;
    }
    if (line[i] == '"') quoted = !quoted;
    cur += line[i];
  }
  return fields;
}

std::string show(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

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

double parse_number(Reader& r, const Field& f, int line, const std::string& key) {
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

}  // namespace

TimeHistory parse_time_history_csv(std::istream& in, const std::string& file_name,
                                   const CsvReadOptions& o) {
  Reader r{file_name};
  std::string line;
  int line_no = 0;
  std::vector<Field> header;
  int header_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    header = split(line, o.delimiter);
    header_line = line_no;
    break;
  }
  if (header_line == 0) {
    r.fail(1, 1, "header", "empty file; expected a header row of column names");
  }
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i].text.empty()) {
      r.fail(header_line, header[i].column, "header",
             "empty column name (column " + std::to_string(i + 1) + "); expected a name");
    }
    for (size_t j = 0; j < i; ++j) {
      if (header[j].text == header[i].text) {
        r.fail(header_line, header[i].column, "header",
               "'" + header[i].text + "' appears twice; expected unique column names");
      }
    }
  }
  auto find_column = [&](const std::string& name, const std::string& key) {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i].text == name) return i;
    }
    std::string names;
    for (const Field& f : header) names += (names.empty() ? "" : ", ") + f.text;
    r.fail(header_line, 1, key, "'" + name + "' not in the header; expected one of: " + names);
  };

  std::vector<Column> cols;
  const bool has_time = !o.time_column.empty();
  if (has_time) cols.push_back(make_column(o.time_column, find_column(o.time_column, "time_column"), 1.0));
  if (o.channels.empty()) {
    for (size_t i = 0; i < header.size(); ++i) {
      if (!has_time || i != cols[0].index) cols.push_back(make_column(header[i].text, i, 1.0));
    }
  } else {
    for (const CsvChannel& ch : o.channels) {
      if (!std::isfinite(ch.scale) || ch.scale == 0.0) {
        r.fail(header_line, 1, "channels." + ch.column + ".scale",
               show(ch.scale) + "; expected a finite non-zero factor to SI");
      }
      cols.push_back(make_column(ch.column, find_column(ch.column, "channels"), ch.scale));
    }
  }
  if (cols.size() == (has_time ? 1u : 0u)) {
    r.fail(header_line, 1, "channels", "no channel column; expected at least one besides time");
  }

  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::vector<Field> fields = split(line, o.delimiter);
    if (fields.size() < header.size()) {
      r.fail(line_no, static_cast<int>(line.size()) + 1, "row",
             "missing field: " + std::to_string(fields.size()) + " fields; expected " +
                 std::to_string(header.size()) + " (one per header column)");
    }
    if (fields.size() > header.size()) {
      r.fail(line_no, fields[header.size()].column, "row",
             "extra field: " + std::to_string(fields.size()) + " fields; expected " +
                 std::to_string(header.size()) + " (one per header column)");
    }
    for (Column& c : cols) {
      const Field& f = fields[c.index];
      c.values.push_back(f.text.empty() ? std::nullopt
                                        : std::optional(parse_number(r, f, line_no, c.name)));
      c.line.push_back(line_no);
      c.col.push_back(f.column);
    }
  }

  // Lengths: a column ends at its first empty field; a value after that is a gap.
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
  const Index n = static_cast<Index>(length[0]);
  if (n < o.min_samples) {
    const int at = n > 0 ? cols[0].line[n - 1] : header_line;
    r.fail(at, 1, "record", std::to_string(n) + " samples; expected at least " +
                                std::to_string(o.min_samples) + " (min_samples)");
  }

  TimeHistory th;
  size_t first_channel = 0;
  if (has_time) {
    const Column& t = cols[0];
    first_channel = 1;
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
                   " s; expected uniform sampling within a relative " +
                   show(o.time_step_tolerance) + " (time_step_tolerance)");
      }
    }
    const double dt = (*t.values[n - 1] - *t.values[0]) / (n - 1);
    th.sample_rate = 1.0 / dt;
    th.start_time = *t.values[0];
  } else {
    if (!(o.sample_rate > 0.0) || !std::isfinite(o.sample_rate)) {
      r.fail(header_line, 1, "sample_rate",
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
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError("channel '" + name + "' not in the record; expected one of: " + list);
}

TimeHistory read_time_history_csv(const std::filesystem::path& file, const CsvReadOptions& o) {
  std::ifstream in(file);
  if (!in) throw InputError(SourceLocation{file.string()}, "file", "cannot open for reading");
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
