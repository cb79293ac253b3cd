// --cars and --shard: whole numbers only, nothing before, between or after them (issue 12: "21-30x"
// was read as 21-30).
#include "plan/command_inputs.hpp"

#include "support/error_matchers.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

TEST(CommandInputs, CarsAreNOrMinMax) {
  EXPECT_EQ(parse_cars("21-30"), std::make_pair(21, 30));
  EXPECT_EQ(parse_cars("7"), std::make_pair(7, 7));
  for (const char* bad : {"21-30x", "x21-30", "21--30", "21-", "-5", "30-21", "0-201", "21 - 30",
                          "", "99999999999999999999-1", "2.5"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW_MSG(parse_cars(bad), InputError, HasSubstr("--cars: expected N or MIN-MAX"));
  }
}

TEST(CommandInputs, ShardIsIOverN) {
  EXPECT_EQ(parse_shard(""), std::make_pair(0, 1));
  EXPECT_EQ(parse_shard("1/3"), std::make_pair(1, 3));
  for (const char* bad : {"3/2", "1/3x", "1/", "/3", "-1/3", "1/0", "1/4294967297", "1"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW_MSG(parse_shard(bad), InputError, HasSubstr("--shard: expected I/N"));
  }
}

}  // namespace
}  // namespace ecosim
