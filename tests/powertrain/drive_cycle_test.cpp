#include "powertrain/drive_cycle.hpp"

#include "support/error_matchers.hpp"
#include "util/data_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

DriveCycle parse(const std::string& text) {
  return drive_cycle_from_csv(CsvTable::parse(text, "c.csv"), "c");
}

TEST(DriveCycle, ReadsTheShippedCycles) {
  const auto udds = read_drive_cycle(data_dir() / "cycles/udds.csv");
  EXPECT_EQ(udds.name, "udds");
  EXPECT_EQ(udds.time_s.size(), 1370u);
  EXPECT_DOUBLE_EQ(udds.duration_s(), 1369);
  EXPECT_DOUBLE_EQ(udds.dt_s, 1.0);
}

TEST(DriveCycle, GapIsAnError) {
  EXPECT_THROW_MSG(parse("time_s,speed_mps\n0,0\n1,1\n3,2\n"), InputError,
                   HasSubstr("c.csv:4: time_s: gap in the cycle: expected 2 (step 1 s), found 3"));
}

TEST(DriveCycle, DuplicateTimeIsAnError) {
  EXPECT_THROW_MSG(parse("time_s,speed_mps\n0,0\n1,1\n1,2\n"), InputError,
                   HasSubstr("c.csv:4: time_s: duplicate time 1"));
}

TEST(DriveCycle, BackwardsTimeIsAnError) {
  EXPECT_THROW_MSG(parse("time_s,speed_mps\n0,0\n1,1\n0.5,2\n"), InputError,
                   HasSubstr("c.csv:4: time_s: expected increasing times"));
}

TEST(DriveCycle, NegativeSpeedIsAnError) {
  EXPECT_THROW_MSG(parse("time_s,speed_mps\n0,0\n1,-0.5\n"), InputError,
                   HasSubstr("c.csv:3: speed_mps: expected a speed in [0, 100] m/s, found -0.5"));
}

// Issue 12: a 1e30 speed reached the pack model and failed there with exit 1.
TEST(DriveCycle, AnAbsurdSpeedIsAnError) {
  EXPECT_THROW_MSG(parse("time_s,speed_mps\n0,0\n1,1e30\n"), InputError,
                   HasSubstr("c.csv:3: speed_mps: expected a speed in [0, 100] m/s, found 1e+30"));
}

// Issue 19: a time step of 1e300 s was accepted.
TEST(DriveCycle, AnAbsurdTimeStepIsAnError) {
  EXPECT_THROW_MSG(
      parse("time_s,speed_mps\n0,0\n1e300,1\n"), InputError,
      HasSubstr("c.csv:3: time_s: expected a time step of at most 60 s, found 1e+300"));
  EXPECT_DOUBLE_EQ(parse("time_s,speed_mps\n0,0\n60,1\n").dt_s, 60.0);
}

TEST(DriveCycle, MissingColumnOrTooShortIsAnError) {
  EXPECT_THROW_MSG(parse("time_s,speed\n0,0\n1,1\n"), InputError,
                   HasSubstr("missing column 'speed_mps'"));
  EXPECT_THROW_MSG(parse("time_s,speed_mps\n0,0\n"), InputError, HasSubstr("at least 2 samples"));
}

TEST(DriveCycle, OtherTimeStepsAreAccepted) {
  const auto c = parse("time_s,speed_mps\n0,0\n0.5,1\n1.0,2\n");
  EXPECT_DOUBLE_EQ(c.dt_s, 0.5);
}

}  // namespace
}  // namespace ecosim
