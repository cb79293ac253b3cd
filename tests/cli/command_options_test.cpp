// Whole-number and number options: range-checked in 64 bits, never wrapped, with a message that
// names the option, the range and the value (issue 12: --episodes 4294967297 ran 1 episode,
// --seed -1 was accepted, the range message printed a 300-digit number).
#include "cli/command_options.hpp"

#include "support/error_matchers.hpp"

namespace ecosim {
namespace {
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// The error message CLI11 gives for `args`, or "" if they parse.
std::string parse_error(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandOptions, WholeNumbersAreCheckedIn64Bits) {
  for (const char* bad : {"4294967297", "3000000000", "-1", "0", "2.5", "1e3", "12x", "",
                          "99999999999999999999999"}) {
    CLI::App app;
    std::optional<int> episodes;
    add_episodes_option(&app, episodes, "episodes");
    EXPECT_THAT(parse_error(app, {"--episodes", bad}),
                AllOf(HasSubstr("--episodes: expected a whole number in [1, 2147483647], found"),
                      HasSubstr(std::string("'") + bad)))
        << bad;
    EXPECT_FALSE(episodes) << bad;
  }
  CLI::App app;
  std::optional<int> episodes;
  add_episodes_option(&app, episodes, "episodes");
  EXPECT_EQ(parse_error(app, {"--episodes", "2147483647"}), "");
  EXPECT_EQ(episodes, 2147483647);
}

TEST(CommandOptions, ASeedIsNotNegative) {
  CLI::App app;
  std::optional<std::uint64_t> seed;
  add_whole_option(&app, "--seed", seed, 0, 100, "seed");
  EXPECT_THAT(parse_error(app, {"--seed", "-1"}), HasSubstr("--seed: expected a whole number"));
  EXPECT_EQ(parse_error(app, {"--seed", "100"}), "");
  EXPECT_EQ(seed, 100u);
}

TEST(CommandOptions, NumbersAreFiniteAndInRangeAndShortInMessages) {
  for (const std::string& bad :
       std::vector<std::string>{"nan", "inf", "-1", "101", "5x", std::string(300, '9')}) {
    CLI::App app;
    double soc = 90;
    add_number_option(&app, "--soc", soc, 0, 100, "soc");
    const std::string e = parse_error(app, {"--soc", bad});
    EXPECT_THAT(e, HasSubstr("--soc: expected a number in [0, 100], found")) << bad;
    EXPECT_LT(e.size(), 120u) << e;
    EXPECT_EQ(soc, 90);
  }
}

}  // namespace
}  // namespace ecosim
