#include "cli/cli_app.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cli/cycle_command.hpp"
#include "cli/episodes_command.hpp"
#include "cli/eval_command.hpp"
#include "cli/merge_command.hpp"
#include "cli/replay_command.hpp"
#include "cli/report_command.hpp"
#include "cli/run_command.hpp"
#include "cli/train_command.hpp"
#include "util/errors.hpp"
#include "util/version.hpp"

namespace ecosim {

int run_cli(int argc, char** argv) {
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app{
      "ecosim: co-simulation of an energy-efficient autonomous BEV among level-k human "
      "drivers (SUMO + backward powertrain + Jaakkola RL)",
      "ecosim"};
  app.set_version_flag("--version",
                       std::string(version()) + " (" + std::string(git_revision()) + ")");
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 run-time failure, 2 bad input or usage, 3 a check of eval --check\n"
      "failed, 130 interrupted.\n"
      "Run 'ecosim COMMAND --help' for the options of a command.");
  const std::vector<std::pair<std::string, std::function<int()>>> commands = {
      {"cycle", add_cycle_command(app, command_line)},
      {"run", add_run_command(app, command_line)},
      {"train", add_train_command(app, command_line)},
      {"eval", add_eval_command(app, command_line)},
      {"report", add_report_command(app)},
      {"merge", add_merge_command(app)},
      {"episodes", add_episodes_command(app)},
      {"replay", add_replay_command(app)},
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "ecosim: error: %s\nRun 'ecosim --help' for usage.\n", e.what());
    return 2;
  }
  try {
    for (const auto& [name, run] : commands) {
      if (app.got_subcommand(name)) return run();
    }
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "ecosim: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ecosim: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace ecosim
