#include "results/run_record.hpp"

#include <algorithm>
#include <cstdio>

#include "util/binary_io.hpp"
#include "util/version.hpp"

namespace ecosim {

std::string input_fingerprints(const std::vector<InputFile>& files,
                               const std::vector<std::string>& skip) {
  std::string out = "# inputs (role, path, CRC-32 of the content)\n";
  for (const auto& f : files) {
    if (std::find(skip.begin(), skip.end(), f.role) != skip.end()) continue;
    char crc[16];
    std::snprintf(crc, sizeof crc, "%08x", crc32_of(f.content.data(), f.content.size()));
    out += "# " + f.role + " " + f.path.string() + " " + crc + "\n";
  }
  return out;
}

std::int64_t insert_run(SqliteDb& db, const RunRecord& run) {
  SqliteStatement ins(db,
                      "INSERT INTO runs (kind, command_line, config_text, ecosim_version, "
                      "git_revision, sumo_version, seed, started_at, finished_at, run_key) "
                      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
  ins.bind(1, run.kind).bind(2, run.command_line).bind(3, run.config_text);
  ins.bind(4, version()).bind(5, git_revision());
  if (run.sumo_version)
    ins.bind(6, std::string_view(*run.sumo_version));
  else
    ins.bind_null(6);
  if (run.seed)
    ins.bind(7, *run.seed);
  else
    ins.bind_null(7);
  ins.bind(8, run.started_at);
  if (run.finished_at)
    ins.bind(9, std::string_view(*run.finished_at));
  else
    ins.bind_null(9);
  if (run.run_key)
    ins.bind(10, std::string_view(*run.run_key));
  else
    ins.bind_null(10);
  ins.run();
  const std::int64_t id = db.last_insert_rowid();
  SqliteStatement file(
      db, "INSERT INTO run_files (run_id, role, path, content) VALUES (?1, ?2, ?3, ?4)");
  for (const auto& f : run.files) {
    file.bind(1, id).bind(2, f.role).bind(3, f.path.string()).bind(4, f.content);
    file.run();
  }
  return id;
}

}  // namespace ecosim
