#include "signal/csv_table.h"

#include <istream>
#include <string_view>

namespace tmdfe::signal {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<CsvField> split(std::string_view line, char delimiter) {
  std::vector<CsvField> fields;
  bool quoted = false;
  for (std::size_t start = 0, i = 0; i <= line.size(); ++i) {
    if (i < line.size() && (line[i] != delimiter || quoted)) {
      if (line[i] == '"') quoted = !quoted;
      continue;
    }
    std::size_t first = start;
    while (first < i && is_blank(line[first])) ++first;
    std::string_view text = trim(line.substr(first, i - first));
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
      text = trim(text.substr(1, text.size() - 2));
    }
    fields.push_back({std::string(text), static_cast<int>(first) + 1});
    start = i + 1;
  }
  return fields;
}

}  // namespace

CsvTableReader::CsvTableReader(std::istream& in, CsvSyntax syntax) : in_(in), syntax_(syntax) {}

bool CsvTableReader::next(CsvRow& row) {
  while (std::getline(in_, text_)) {
    ++line_;
    if (line_ == 1 && text_.starts_with("\xEF\xBB\xBF")) text_.erase(0, 3);  // UTF-8 BOM
    if (!text_.empty() && text_.back() == '\r') text_.pop_back();
    const std::string_view content = trim(text_);
    if (content.empty() || (syntax_.comment != '\0' && content.front() == syntax_.comment)) {
      continue;
    }
    row.line = line_;
    row.end_column = static_cast<int>(text_.size()) + 1;
    row.fields = split(text_, syntax_.delimiter);
    return true;
  }
  return false;
}

}  // namespace tmdfe::signal
