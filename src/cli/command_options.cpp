#include "cli/command_options.hpp"

namespace ecosim {

CLI::App* add_command(CLI::App& app, const std::string& name, const std::string& description,
                      const std::string& footer) {
  CLI::App* cmd = app.add_subcommand(name, description);
  if (!footer.empty()) cmd->footer(footer);
  return cmd;
}

void add_input_file(CLI::App* cmd, const std::string& name, std::string& target,
                    const std::string& what) {
  cmd->add_option(name, target, what)->required()->check(CLI::ExistingFile);
}

void add_episodes_option(CLI::App* cmd, std::optional<int>& target, const std::string& what) {
  cmd->add_option("--episodes", target, what)->check(CLI::PositiveNumber);
}

void add_quiet_flag(CLI::App* cmd, bool& target) {
  cmd->add_flag("--quiet", target, "No progress or summary output");
}

}  // namespace ecosim
