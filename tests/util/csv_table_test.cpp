#include "util/csv_table.hpp"

#include "support/error_matchers.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

TEST(CsvTable, ParsesHeaderCommentsAndRows) {
  const auto t = CsvTable::parse("# note\nx, y\n1,2\n\n3 ,4.5\n", "f.csv");
  EXPECT_EQ(t.header(), (std::vector<std::string>{"x", "y"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at(1, 1), 4.5);
  EXPECT_EQ(t.line_of(1), 5);
  EXPECT_EQ(t.column_values("x"), (std::vector<double>{1, 3}));
}

TEST(CsvTable, ErrorsNameTheFileAndLine) {
  EXPECT_THROW_MSG(CsvTable::parse("x,y\n1,2\n3\n", "f.csv"), InputError,
                   HasSubstr("f.csv:3: expected 2 fields"));
  EXPECT_THROW_MSG(CsvTable::parse("x,y\n1,abc\n", "f.csv"), InputError,
                   HasSubstr("f.csv:2: column 'y': expected a finite number, found 'abc'"));
  EXPECT_THROW_MSG(CsvTable::parse("x,y\n1,nan\n", "f.csv"), InputError, HasSubstr("f.csv:2"));
  EXPECT_THROW_MSG(CsvTable::parse("", "f.csv"), InputError, HasSubstr("f.csv: empty file"));
  EXPECT_THROW_MSG(CsvTable::parse("x,y\n", "f.csv"), InputError, HasSubstr("no data rows"));
  const auto t = CsvTable::parse("# c\nx,y\n1,2\n", "f.csv");
  EXPECT_THROW_MSG(t.column("z"), InputError,
                   HasSubstr("f.csv:2: missing column 'z' (found x, y)"));
}

TEST(CsvTable, MissingFileIsAnInputError) {
  EXPECT_THROW_MSG(CsvTable::read("/nonexistent/f.csv"), InputError,
                   HasSubstr("/nonexistent/f.csv: cannot open file"));
}

}  // namespace
}  // namespace ecosim
