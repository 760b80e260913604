// CsvTable: reading run-directory CSVs and hand-made tables by column name (RFC 4180 quoting,
// '#' comment lines, "# units:" line). Exact comparisons; errors must name file, line, column.
#include "csv_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rotorwake::cli {
namespace {

TEST(CsvReader, SkipsCommentsAndBlankLinesAndReadsUnits) {
  const std::string text =
      "# a comment\n"
      "# units: t=s, p_deg_s=deg_s\n"
      "t, p_deg_s\r\n"
      "\n"
      "0, +1.5\r\n"
      "# a comment between rows\n"
      "1e-3,-2\n";
  CsvTable table;
  ASSERT_TRUE(CsvTable::Parse(text, "roll.csv", &table).ok());
  EXPECT_EQ(table.column_names(), (std::vector<std::string>{"t", "p_deg_s"}));
  EXPECT_EQ(table.Unit("p_deg_s"), "deg_s");
  std::vector<double> t, p;
  ASSERT_TRUE(table.Column("t", &t).ok());
  ASSERT_TRUE(table.Column("p_deg_s", &p).ok());
  EXPECT_EQ(t, (std::vector<double>{0.0, 1e-3}));
  EXPECT_EQ(p, (std::vector<double>{1.5, -2.0}));
}

TEST(CsvReader, QuotedFieldsKeepCommasQuotesAndLineBreaks) {
  const std::string text = "name,x\n\"a, \"\"b\"\"\n# not a comment\",1\n";
  CsvTable table;
  ASSERT_TRUE(CsvTable::Parse(text, "q.csv", &table).ok());
  std::vector<std::string> names;
  ASSERT_TRUE(table.TextColumn("name", &names).ok());
  EXPECT_EQ(names, std::vector<std::string>{"a, \"b\"\n# not a comment"});
}

TEST(CsvReader, MissingColumnErrorListsTheColumns) {
  CsvTable table;
  ASSERT_TRUE(CsvTable::Parse("time_s,main.CT\n0,0.008\n", "history.csv", &table).ok());
  std::vector<double> values;
  const Status status = table.Column("main.CQ", &values);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.message(), "history.csv: no column 'main.CQ' (columns: time_s, main.CT)");
  EXPECT_FALSE(table.HasColumn("main.CQ"));
}

TEST(CsvReader, BadCellAndRaggedRowNameTheLine) {
  CsvTable table;
  ASSERT_TRUE(CsvTable::Parse("# units: a=s\na\n1\nfoo\n", "t.csv", &table).ok());
  std::vector<double> values;
  const Status bad_cell = table.Column("a", &values);
  ASSERT_FALSE(bad_cell.ok());
  EXPECT_EQ(bad_cell.message(), "t.csv:4: column 'a': 'foo' is not a number");

  const Status ragged = CsvTable::Parse("a,b\n1,2\n3\n", "r.csv", &table);
  ASSERT_FALSE(ragged.ok());
  EXPECT_EQ(ragged.message(), "r.csv:3: 1 fields, header has 2");
  EXPECT_EQ(table.num_rows(), 0u);  // left empty on error

  EXPECT_FALSE(CsvTable::Parse("a,a\n", "d.csv", &table).ok());
  EXPECT_FALSE(CsvTable::Parse("a\n\"open\n", "u.csv", &table).ok());
  EXPECT_FALSE(CsvTable::Parse("# only comments\n", "e.csv", &table).ok());
}

TEST(CsvReader, MissingFileNamesThePath) {
  CsvTable table;
  const Status status = CsvTable::Read("/nonexistent/rotorwake/roll.csv", &table);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("/nonexistent/rotorwake/roll.csv"), std::string::npos);
}

// A spreadsheet's UTF-8 byte-order mark does not become part of the first column's name.
TEST(CsvReader, ByteOrderMarkIsNotPartOfTheHeader) {
  CsvTable table;
  ASSERT_TRUE(CsvTable::Parse("\xEF\xBB\xBFtime_s,p_deg_s\n0,1\n", "roll.csv", &table).ok());
  EXPECT_TRUE(table.HasColumn("time_s"));
  std::vector<double> t;
  EXPECT_TRUE(table.Column("time_s", &t).ok());
}

}  // namespace
}  // namespace rotorwake::cli
