#pragma once
// What the timed benchmark tools share: their command line (CLI11), wall-clock timing and the
// error handling of main.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>

namespace ecosim::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// --episodes N and --reps N, their defaults the values `episodes` and `reps` hold.
inline void add_repetition_options(CLI::App& app, int& episodes, int& reps) {
  app.add_option("--episodes", episodes,
                 "Episodes per arm and repetition (default " + std::to_string(episodes) + ")")
      ->check(CLI::PositiveNumber);
  app.add_option("--reps", reps, "Repetitions of each arm (default " + std::to_string(reps) + ")")
      ->check(CLI::PositiveNumber);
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
