#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include "cli/cli_app.hpp"

namespace ecosim::test {

int run_ecosim_plain(std::vector<std::string> args) {
  args.insert(args.begin(), "ecosim");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return run_cli(static_cast<int>(argv.size()), argv.data());
}

CliResult run_ecosim(std::vector<std::string> args) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int code = run_ecosim_plain(std::move(args));
  const std::string out = testing::internal::GetCapturedStdout();
  return {code, out, testing::internal::GetCapturedStderr()};
}

}  // namespace ecosim::test
