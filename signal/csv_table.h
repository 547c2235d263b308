#pragma once
/// \file The one CSV reader: rows of fields, each with the line and column it came from, for
/// the readers that interpret them and word their own messages (time histories in
/// signal/csv_reader.h, the spectrum load table in study/case/).
#include <iosfwd>
#include <string>
#include <vector>

namespace tmdfe::signal {

/// One field: without the blanks around it and without double quotes around that.
struct CsvField {
  std::string text;
  int column = 0;  ///< 1-based character column of the text (past the leading blanks)
};

/// One non-blank line split at the delimiter (outside double quotes).
struct CsvRow {
  int line = 0;        ///< 1-based line number
  int end_column = 0;  ///< 1-based column just past the line's last character
  std::vector<CsvField> fields;
};

/// What separates fields and what is skipped.
struct CsvSyntax {
  char delimiter = ',';
  /// A line whose first non-blank character is this one is skipped; '\0': no comment lines.
  char comment = '\0';
};

/// Reads CSV text row by row. Blank lines are skipped; a UTF-8 byte-order mark and CR-LF line
/// ends are accepted. Hand-written: no Debian-packaged C++ CSV library reports the line and
/// column of each field, which the error messages need.
class CsvTableReader {
 public:
  explicit CsvTableReader(std::istream& in, CsvSyntax syntax = {});
  /// The next row; false at the end of the input (the stream's state tells a read error).
  bool next(CsvRow& row);

 private:
  std::istream& in_;
  CsvSyntax syntax_;
  int line_ = 0;  ///< lines read so far
  std::string text_;
};

}  // namespace tmdfe::signal
