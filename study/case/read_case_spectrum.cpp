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

/// One comma-separated value, trimmed of blanks, and the 1-based column where it starts.
struct Cell {
  std::string_view text;
  int column = 0;
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

/// 'text' (built by append: g++ 12 warns falsely on "'" + std::string).
std::string quoted(std::string_view text) { return std::string("'").append(text).append("'"); }

std::vector<Cell> split(std::string_view line) {
  std::vector<Cell> out;
  for (std::size_t start = 0;;) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    std::size_t a = start, b = end;
    while (a < b && is_blank(line[a])) ++a;
    while (b > a && is_blank(line[b - 1])) --b;
    out.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (end == line.size()) return out;
    start = end + 1;
  }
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

  void check_header(const std::vector<Cell>& cells, int line) const {
    if (cells.size() == 1 && cells[0].text.find_first_of(";\t") != std::string_view::npos) {
      fail(line, 1, "header",
           quoted(cells[0].text) + "; expected columns separated by commas, e.g. " +
               "f_hz,Fx_re,Fx_im,Fy_re,Fy_im,Fz_re,Fz_im");
    }
    for (std::size_t i = 0; i < std::min(cells.size(), kAllColumns); ++i) {
      if (cells[i].text != kColumns[i]) {
        fail(line, cells[i].column, label(i),
             quoted(cells[i].text) + "; expected the column name '" + kColumns[i] +
                 "' (the first line names the columns)");
      }
    }
    if (cells.size() != kForceColumns && cells.size() != kAllColumns) {
      fail(line, 1, "header",
           std::to_string(cells.size()) + " columns; expected " + std::string(kHeaderRule));
    }
  }

  double value(const Cell& cell, int line, std::size_t i) const {
    double v = 0;
    if (!parse_number(cell.text, v)) {
      const std::string shown = cell.text.empty() ? "no value" : quoted(cell.text);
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
  std::ifstream in(p, std::ios::binary);
  if (!in) f.fail("'" + name + "': cannot open " + d.file + " (" + std::strerror(errno) + ")");

  const SpectrumFile csv(d.file, f);
  std::size_t n_columns = 0;  // from the header
  int header_line = 0, previous_line = 0;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string_view s = line;
    if (line_no == 1 && s.starts_with("\xEF\xBB\xBF")) s.remove_prefix(3);  // UTF-8 BOM
    const std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos || s[first] == '#') continue;
    const std::vector<Cell> cells = split(s);
    if (n_columns == 0) {
      csv.check_header(cells, line_no);
      n_columns = cells.size();
      header_line = line_no;
      continue;
    }
    if (cells.size() != n_columns) {
      const int column =
          cells.size() > n_columns ? cells[n_columns].column : static_cast<int>(s.size()) + 1;
      csv.fail(line_no, column, "",
               std::to_string(cells.size()) + " values; expected " + std::to_string(n_columns) +
                   ", one per column of the header (line " + std::to_string(header_line) + ")");
    }
    const double hz = csv.value(cells[0], line_no, 0);
    if (!(hz >= 0)) {
      csv.fail(line_no, cells[0].column, SpectrumFile::label(0),
               std::string(cells[0].text) + "; expected f_hz >= 0 (Hz)");
    }
    if (!d.table_hz.empty() && !(hz > d.table_hz.back())) {
      csv.fail(line_no, cells[0].column, SpectrumFile::label(0),
               std::string(cells[0].text) + "; expected f_hz > " + fmt(d.table_hz.back()) +
                   " (Hz), the frequency on line " + std::to_string(previous_line) +
                   " (rows in increasing frequency)");
    }
    std::array<Complex, 6> row{};
    for (std::size_t k = 0; 2 * k + 2 < n_columns; ++k) {
      row[k] = Complex(csv.value(cells[2 * k + 1], line_no, 2 * k + 1),
                       csv.value(cells[2 * k + 2], line_no, 2 * k + 2));
    }
    d.table_hz.push_back(hz);
    d.table_values.push_back(row);
    previous_line = line_no;
  }
  if (in.bad()) f.fail("'" + name + "': cannot read " + d.file);
  if (n_columns == 0) {
    csv.fail(1, 1, "",
             "the file is empty; expected a header line with " + std::string(kHeaderRule) +
                 " columns, then one row per frequency");
  }
  if (d.table_hz.empty()) {
    csv.fail(header_line, 1, "", "a header but no rows; expected at least one row of values");
  }
}

}  // namespace tmdfe::study::detail
