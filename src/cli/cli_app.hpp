#pragma once

namespace ecosim {

// Parses the command line, runs the subcommand and maps errors to exit codes:
// 0 success, 1 run-time failure, 2 bad input or usage. Prints "ecosim: error: ..." on failure.
int run_cli(int argc, char** argv);

}  // namespace ecosim
