#include "cli/report_command.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_options.hpp"
#include "util/data_dir.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"

extern char** environ;

namespace ecosim {
namespace {

struct ReportOptions {
  std::string db, out, campaign;
  std::vector<std::string>
      training;  // Fig. 1.3's curves: one database per training, or one for all
};

// The figures and the report are drawn by matplotlib (Python 3 from Debian): this command runs
// tools/report/ecosim_report.py and returns its exit code (0 written, 2 bad input).
int execute(const ReportOptions& o) {
  require_regular_if_exists(o.db, "RESULTS");
  for (const auto& t : o.training) require_regular_if_exists(t, "--training");
  const std::filesystem::path script = tools_dir() / "report" / "ecosim_report.py";
  if (!std::filesystem::exists(script)) {
    throw Error(script.string() +
                ": the report script is missing (set ECOSIM_TOOLS_DIR to the tools/ directory "
                "of an ecosim checkout)");
  }
  // Debian's interpreter first: it is the one python3-matplotlib installs into (a python3 found
  // first on PATH, e.g. in a virtual environment, may lack it).
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::vector<std::string> args = {python, script.string(), o.db, "--out", o.out};
  if (!o.campaign.empty()) args.insert(args.end(), {"--campaign", o.campaign});
  for (const auto& t : o.training) args.insert(args.end(), {"--training", t});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    throw Error(std::string("cannot start python3 (") + std::strerror(rc) +
                "); the report needs Python 3 with matplotlib (apt install python3-matplotlib)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error(std::string("waiting for python3: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  throw Error("the report script was stopped by signal " + std::to_string(WTERMSIG(status)));
}

}  // namespace

std::function<int()> add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = add_command(
      app, "report",
      "Figures 1.3-1.6, tables, provenance and the paper's five findings from an eval campaign",
      "Writes DIR/report.md, DIR/report.html (with the figures embedded) and the figures as PNG "
      "(docs/evaluation.md). A partial campaign gives a report that lists the missing cells. "
      "Needs Python 3 with matplotlib.");
  add_input_file(cmd, "RESULTS", o->db, "Results database written by `ecosim eval`");
  cmd->add_option("--out", o->out, "Directory for the report and figures")->required();
  cmd->add_option("--campaign", o->campaign, "Campaign name (default: the newest in RESULTS)");
  cmd->add_option("--training", o->training,
                  "Training-curves database for Fig. 1.3; may be given once per training "
                  "(default: NAME.train.db beside each of the campaign's policy files NAME.policy, "
                  "as `ecosim train` writes them for the shipped policies)");
  return [o]() { return execute(*o); };
}

}  // namespace ecosim
