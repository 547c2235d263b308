/// \file Reader for a spectrum load's CSV table: frequency (Hz) against complex force (and
/// optionally moment) components, as written by force identification.
#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "signal/csv_table.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kForceColumns = 7, kAllColumns = 13;
const char* const kColumns[kAllColumns] = {"f_hz",  "Fx_re", "Fx_im", "Fy_re", "Fy_im",
                                           "Fz_re", "Fz_im", "Mx_re", "Mx_im", "My_re",
                                           "My_im", "Mz_re", "Mz_im"};
constexpr const char* kHeaderRule =
    "7 (f_hz, Fx_re, Fx_im, Fy_re, Fy_im, Fz_re, Fz_im) or 13 (those, then Mx_re, Mx_im, "
    "My_re, My_im, Mz_re, Mz_im)";

/// 'text' (built by append: g++ 12 warns falsely on "'" + std::string).
std::string single_quoted(std::string_view text) {
  return std::string("'").append(text).append("'");
}

/// Reports problems as "csv:line:col: column: what; file of <key> at <case position>".
class SpectrumFile {
 public:
  SpectrumFile(std::string path, const Field& from) : path_(std::move(path)), from_(from) {}

  [[noreturn]] void fail(int line, int column, const std::string& label,
                         const std::string& what) const {
    const std::string origin = "; file of " + from_.path() + " at " + from_.where().str();
    const SourceLocation where{path_, line, column};
    if (label.empty()) throw InputError(where.str() + ": " + what + origin);
    throw InputError(where, label, what + origin);
  }

  static std::string label(std::size_t i) {
    return std::string(kColumns[i]) + " (column " + std::to_string(i + 1) + ")";
  }

  void check_header(const std::vector<signal::CsvField>& cells, int line) const {
    if (cells.size() == 1 && cells[0].text.find_first_of(";\t") != std::string_view::npos) {
      fail(line, 1, "header",
           single_quoted(cells[0].text) + "; expected columns separated by commas, e.g. " +
               "f_hz,Fx_re,Fx_im,Fy_re,Fy_im,Fz_re,Fz_im");
    }
    for (std::size_t i = 0; i < std::min(cells.size(), kAllColumns); ++i) {
      if (cells[i].text != kColumns[i]) {
        fail(line, cells[i].column, label(i),
             single_quoted(cells[i].text) + "; expected the column name '" + kColumns[i] +
                 "' (the first line names the columns)");
      }
    }
    if (cells.size() != kForceColumns && cells.size() != kAllColumns) {
      fail(line, 1, "header",
           std::to_string(cells.size()) + " columns; expected " + std::string(kHeaderRule));
    }
  }

  void check_row(const signal::CsvRow& row, const signal::CsvRow& header) const {
    const std::size_t n = header.fields.size();
    if (row.fields.size() != n) {
      const int column = row.fields.size() > n ? row.fields[n].column : row.end_column;
      fail(row.line, column, "",
           std::to_string(row.fields.size()) + " values; expected " + std::to_string(n) +
               ", one per column of the header (line " + std::to_string(header.line) + ")");
    }
  }

  /// f_hz of a row: >= 0 and above `previous` (the table so far), whose last row was on line
  /// `previous_line`.
  double frequency(const signal::CsvField& cell, int line, const std::vector<double>& previous,
                   int previous_line) const {
    const double hz = value(cell, line, 0);
    if (!(hz >= 0)) fail(line, cell.column, label(0), cell.text + "; expected f_hz >= 0 (Hz)");
    if (!previous.empty() && !(hz > previous.back())) {
      fail(line, cell.column, label(0),
           cell.text + "; expected f_hz > " + fmt(previous.back()) +
               " (Hz), the frequency on line " + std::to_string(previous_line) +
               " (rows in increasing frequency)");
    }
    return hz;
  }

  double value(const signal::CsvField& cell, int line, std::size_t i) const {
    double v = 0;
    if (!parse_number(cell.text, v)) {
      const std::string shown = cell.text.empty() ? "no value" : single_quoted(cell.text);
      const char* unit = i == 0 ? "Hz" : i < kForceColumns ? "N" : "N*m";
      fail(line, cell.column, label(i), shown + "; expected a number (" + unit + ")");
    }
    return v;
  }

 private:
  std::string path_;
  const Field& from_;
};

}  // namespace

void read_spectrum(const Field& f, LoadDef& d) {
  const std::string name = text(f, "a CSV file name");
  if (name.empty()) f.fail_expected("a CSV file name");
  fs::path p(name);
  if (p.is_relative()) p = fs::path(f.file()).parent_path() / p;
  d.file = p.string();
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    f.fail("'" + name + "': " + d.file + " is a directory; expected a CSV file");
  }
  if (fs::exists(p, ec) && !fs::is_regular_file(p, ec)) {
    // A device or pipe (/dev/zero, /dev/stdin) would be read without end.
    f.fail("'" + name + "': " + d.file + " is not a regular file; expected a CSV file");
  }
  std::ifstream in(p, std::ios::binary);
  if (!in) f.fail("'" + name + "': cannot open " + d.file + " (" + std::strerror(errno) + ")");
  parse_spectrum(in, f, d);
}

void parse_spectrum(std::istream& in, const Field& f, LoadDef& d) {
  const std::string name = text(f, "a CSV file name");
  const SpectrumFile csv(d.file, f);
  signal::CsvTableReader rows(in, {.delimiter = ',', .comment = '#'});
  signal::CsvRow header, row;
  if (!rows.next(header)) {
    if (in.bad()) f.fail("'" + name + "': cannot read " + d.file);
    csv.fail(1, 1, "",
             "the file is empty; expected a header line with " + std::string(kHeaderRule) +
                 " columns, then one row per frequency");
  }
  csv.check_header(header.fields, header.line);
  int previous_line = 0;
  while (rows.next(row)) {
    csv.check_row(row, header);
    const std::vector<signal::CsvField>& cells = row.fields;
    const double hz = csv.frequency(cells[0], row.line, d.table_hz, previous_line);
    std::array<Complex, 6> values{};
    for (std::size_t k = 0; 2 * k + 2 < cells.size(); ++k) {
      values[k] = Complex(csv.value(cells[2 * k + 1], row.line, 2 * k + 1),
                          csv.value(cells[2 * k + 2], row.line, 2 * k + 2));
    }
    d.table_hz.push_back(hz);
    d.table_values.push_back(values);
    previous_line = row.line;
  }
  if (in.bad()) f.fail("'" + name + "': cannot read " + d.file);
  if (d.table_hz.empty()) {
    csv.fail(header.line, 1, "", "a header but no rows; expected at least one row of values");
  }
}

}  // namespace tmdfe::study::detail
