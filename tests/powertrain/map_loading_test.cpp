#include "powertrain/map_loading.hpp"

#include "support/error_matchers.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

TEST(MapLoading, Table1DFromColumns) {
  const auto t = table1d_from_csv(CsvTable::parse("a,b\n0,1\n2,5\n", "m.csv"), "a", "b");
  EXPECT_DOUBLE_EQ(t(1).value, 3);
}

TEST(MapLoading, NonIncreasingAxisNamesFileAndRow) {
  const auto csv = CsvTable::parse("a,b\n0,1\n2,5\n2,6\n", "m.csv");
  EXPECT_THROW_MSG(
      table1d_from_csv(csv, "a", "b"), InputError,
      HasSubstr("m.csv:4: column 'a': expected strictly increasing values, found 2 then 2"));
}

TEST(MapLoading, MissingColumnNamesFile) {
  const auto csv = CsvTable::parse("a,c\n0,1\n2,5\n", "m.csv");
  EXPECT_THROW_MSG(table1d_from_csv(csv, "a", "b"), InputError,
                   HasSubstr("m.csv:1: missing column 'b'"));
}

TEST(MapLoading, Table2DFromLongFormat) {
  const auto csv = CsvTable::parse("x,y,v\n0,0,1\n0,1,2\n10,0,3\n10,1,4\n", "g.csv");
  const auto t = table2d_from_csv(csv, "x", "y", "v");
  EXPECT_EQ(t.x().size(), 2);
  EXPECT_EQ(t.y().size(), 2);
  EXPECT_DOUBLE_EQ(t(5, 0.5).value, 2.5);
  EXPECT_DOUBLE_EQ(t(10, 0).value, 3);
}

TEST(MapLoading, Table2DWrongShapeNamesFileAndRow) {
  // Second x has a different y value at row 5 of the file.
  EXPECT_THROW_MSG(
      table2d_from_csv(CsvTable::parse("x,y,v\n0,0,1\n0,1,2\n10,0,3\n10,2,4\n", "g.csv"), "x", "y",
                       "v"),
      InputError, HasSubstr("g.csv:5: expected the grid point (x 10, y 1), found (10, 2)"));
  // A row missing from the grid.
  EXPECT_THROW_MSG(
      table2d_from_csv(CsvTable::parse("x,y,v\n0,0,1\n0,1,2\n10,0,3\n", "g.csv"), "x", "y", "v"),
      InputError, HasSubstr("g.csv: expected a full grid of 2 y values per x"));
  // x going down.
  EXPECT_THROW_MSG(table2d_from_csv(CsvTable::parse("x,y,v\n5,0,1\n5,1,2\n1,0,3\n1,1,4\n", "g.csv"),
                                    "x", "y", "v"),
                   InputError, HasSubstr("g.csv:4: column 'x': expected strictly increasing"));
}

}  // namespace
}  // namespace ecosim
