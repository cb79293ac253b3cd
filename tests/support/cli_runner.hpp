#pragma once
// Runs the ecosim command line in-process and captures what it prints.
#include <string>
#include <vector>

namespace ecosim::test {

struct CliResult {
  int code;
  std::string out, err;
};

CliResult run_ecosim(std::vector<std::string> args);
// Without capturing output (for child processes).
int run_ecosim_plain(std::vector<std::string> args);

}  // namespace ecosim::test
