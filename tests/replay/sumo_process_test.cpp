// SUMO as a child process: arguments passed as they are, and a child that fails is reported at
// once with what it printed.
#include "replay/sumo_process.hpp"

#include <chrono>

#include "support/error_matchers.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::AllOf;
using ::testing::HasSubstr;

// A stand-in for sumo that prints and exits: connect() says so within a second, with the output,
// instead of retrying for a minute.
TEST(SumoProcess, AChildThatExitsIsReportedAtOnceWithItsOutput) {
  SumoProcess p({"sh", "-c", "echo 'Error: no such net'; exit 3"});
  const auto t = std::chrono::steady_clock::now();
  EXPECT_THROW_MSG(p.connect(30), Error,
                   AllOf(HasSubstr("sh exited with status 3"), HasSubstr("no such net")));
  EXPECT_LT(std::chrono::steady_clock::now() - t, std::chrono::seconds(5));
}

// An argument with a space reaches the child as one argument (no shell in between).
TEST(SumoProcess, PassesAnArgumentWithASpaceWhole) {
  SumoProcess p({"sh", "-c", "printf '[%s]' \"$0\"; exit 1", "/tmp/a space/scenario.sumocfg"});
  EXPECT_THROW(p.connect(30), Error);
  EXPECT_EQ(p.output(), "[/tmp/a space/scenario.sumocfg]");
}

TEST(SumoProcess, AMissingBinaryIsAnError) {
  EXPECT_THROW_MSG(
      SumoProcess({"no-such-sumo-binary"}), Error,
      AllOf(HasSubstr("cannot start no-such-sumo-binary"), HasSubstr("No such file or directory")));
}

}  // namespace
}  // namespace ecosim
