#pragma once
// What the timed benchmark tools share: their command line (CLI11), wall-clock timing and the
// error handling of main.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>

namespace ecosim::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Parses the options added to `app` (exits with CLI11's message and code on --help or an error),
// then runs `body`, printing "NAME: error: ..." and returning 1 if it throws.
template <typename Body>
int run_tool(CLI::App& app, int argc, char** argv, Body body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", app.get_name().c_str(), e.what());
    return 1;
  }
}

}  // namespace ecosim::bench
