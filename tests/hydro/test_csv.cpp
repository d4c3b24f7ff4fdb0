#include "hydro/csv.hpp"

#include <gtest/gtest.h>

namespace hydro {
namespace {

TEST(Csv, ReadsCommentsHeaderAndNumbers) {
  const auto table = CsvTable::parse("# comment\n\nname,value\nY_v,-0.0165\nN_r, -0.0047 \n", "t.csv");
  ASSERT_EQ(table.row_count(), 2u);
  EXPECT_EQ(table.cell(0, table.require_column("name")), "Y_v");
  EXPECT_DOUBLE_EQ(table.number(1, table.require_column("value")), -0.0047);
  EXPECT_EQ(table.line_of(1), 5);
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  const auto table = CsvTable::parse("a,b\n1,x\n", "ships.csv");
  try {
    (void)table.number(0, 1);
    FAIL() << "expected CsvError";
  } catch (const CsvError& error) {
    EXPECT_STREQ(error.what(), "ships.csv:2: column 'b': expected a number, got 'x'");
  }
  EXPECT_THROW((void)table.require_column("c"), CsvError);
  EXPECT_THROW((void)CsvTable::parse("a,b\n1\n", "short.csv"), CsvError);
  EXPECT_THROW((void)CsvTable::parse("# only comments\n", "empty.csv"), CsvError);
  EXPECT_THROW((void)CsvTable::parse("a\nnan\n", "nan.csv").number(0, 0), CsvError);
  EXPECT_THROW((void)CsvTable::read_file("/nonexistent/file.csv"), CsvError);
  EXPECT_THROW((void)CsvTable::parse("a\n1e400\n", "overflow.csv").number(0, 0), CsvError);
  EXPECT_EQ(CsvTable::parse("a\n1e-400\n", "underflow.csv").number(0, 0), 0.0);  // underflow reads as zero
}

}  // namespace
}  // namespace hydro
