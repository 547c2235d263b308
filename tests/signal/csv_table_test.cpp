/// \file The CSV row reader both CSV formats use: fields, their columns, skipped lines.
#include "signal/csv_table.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace tmdfe::signal {
namespace {

std::vector<CsvRow> rows(const std::string& text, CsvSyntax syntax = {}) {
  std::istringstream in(text);
  CsvTableReader reader(in, syntax);
  std::vector<CsvRow> out;
  for (CsvRow row; reader.next(row);) out.push_back(row);
  return out;
}

TEST(CsvTable, FieldsAreTrimmedAndUnquotedWithTheColumnOfTheirText) {
  const auto r = rows("a, \"b,c\" ,,  d\n");
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].fields.size(), 4u);
  EXPECT_EQ(r[0].fields[0].text, "a");
  EXPECT_EQ(r[0].fields[1].text, "b,c");
  EXPECT_EQ(r[0].fields[1].column, 4);
  EXPECT_EQ(r[0].fields[2].text, "");
  EXPECT_EQ(r[0].fields[2].column, 11);
  EXPECT_EQ(r[0].fields[3].text, "d");
  EXPECT_EQ(r[0].fields[3].column, 14);
  EXPECT_EQ(r[0].end_column, 15);
}

TEST(CsvTable, SkipsBlankLinesAndCommentsAndAcceptsBomAndCrLf) {
  const auto r = rows("\xEF\xBB\xBFx;y\r\n  \r\n # note\r\n1;2\r\n", {';', '#'});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].line, 1);
  EXPECT_EQ(r[0].fields[0].column, 1);
  EXPECT_EQ(r[0].end_column, 4);
  EXPECT_EQ(r[1].line, 4);
  EXPECT_EQ(r[1].fields[1].text, "2");
}

TEST(CsvTable, WithoutACommentCharacterAHashLineIsARow) {
  const auto r = rows("# t,a\n");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].fields[0].text, "# t");
}

}  // namespace
}  // namespace tmdfe::signal
