#pragma once
// What a command records about itself before any work: the run row of the results database, with
// the input files it read and the identity (run_key) by which a rerun finds it again.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "util/distinct_files.hpp"
#include "util/input_file.hpp"

namespace ecosim {

// Which command made a run: stored as text in `runs.kind`, written only through run_kind_text;
// where a kind read back decides something, parse_run_kind names it (merge compares the text of
// two databases as it is).
enum class RunKind { Cycle, Run, Train, Eval, Python };
// "cycle", "run", "train", "eval", "python" (an ecosim.Env run recorded from Python)
const char* run_kind_text(RunKind kind);
// The kind a `runs.kind` text names, or none for a text no ecosim writes.
std::optional<RunKind> parse_run_kind(std::string_view text);

struct RunRecord {
  RunKind kind = RunKind::Run;
  std::optional<std::string> run_key;
  std::string command_line;
  std::string config_text;
  std::optional<std::string> sumo_version;
  std::optional<std::int64_t> seed;
  std::string started_at;
  std::optional<std::string> finished_at;
  std::vector<InputFile> files;
};

// "role path crc32" of each input, one per line: appended to a run's identity so that a rerun only
// continues a run whose inputs have the same contents. Roles in `skip` are left out.
std::string input_fingerprints(const std::vector<InputFile>& files,
                               const std::vector<std::string>& skip = {});

// The input files as the output rule names them: "input <role>" (util/distinct_files.hpp).
std::vector<NamedFile> named_inputs(const std::vector<InputFile>& files);

}  // namespace ecosim
