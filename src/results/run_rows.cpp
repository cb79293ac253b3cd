#include "results/run_rows.hpp"

#include "results/insert_statement.hpp"
#include "util/version.hpp"

namespace ecosim {

std::int64_t insert_run(SqliteDb& db, const RunRecord& run) {
  InsertStatement ins(db, "runs",
                      {"kind", "command_line", "config_text", "ecosim_version", "git_revision",
                       "sumo_version", "seed", "started_at", "finished_at", "run_key"});
  ins.set("kind", run_kind_text(run.kind)).set("command_line", run.command_line);
  ins.set("config_text", run.config_text).set("ecosim_version", version());
  ins.set("git_revision", git_revision()).set("sumo_version", run.sumo_version);
  ins.set("seed", run.seed).set("started_at", run.started_at);
  ins.set("finished_at", run.finished_at).set("run_key", run.run_key);
  ins.insert();
  const std::int64_t id = db.last_insert_rowid();
  InsertStatement file(db, "run_files", {"run_id", "role", "path", "content"});
  for (const auto& f : run.files) {
    file.set("run_id", id).set("role", f.role).set("path", f.path.string());
    file.set("content", f.content).insert();
  }
  return id;
}

}  // namespace ecosim
