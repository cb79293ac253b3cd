#pragma once
// Copying rows between two results databases with the same schema, with ids mapped: what
// `ecosim merge` and the ingest of episodes run on other MPI ranks are made of.
#include <cstdint>
#include <map>
#include <string>

#include "results/sqlite_db.hpp"

namespace ecosim {

// Copies the rows of `table` whose `key_column` is `from_id` in `in` to `out`, with `to_id`
// instead (or, with `skip_key`, without the key: a new row id); with `remap`, `remap_column` is
// mapped through it. Returns the rows copied.
std::int64_t copy_rows(SqliteDb& out, SqliteDb& in, const std::string& table,
                       const std::string& key_column, std::int64_t from_id, std::int64_t to_id,
                       const std::string& remap_column = {},
                       const std::map<std::int64_t, std::int64_t>* remap = nullptr,
                       bool skip_key = false);

// Every episode of run `from_run` in `in` (its summary, per-step rows and collisions) into run
// `to_run` of `out`; returns the episodes copied.
std::int64_t copy_episode_rows(SqliteDb& out, SqliteDb& in, std::int64_t from_run,
                               std::int64_t to_run);

// "INSERT INTO main.TABLE (...) SELECT ?2, ... FROM SCHEMA.TABLE WHERE run_id = ?1": the rows of
// run ?1 of an attached database copied as run ?2, every other column as it is.
std::string insert_select_sql(SqliteDb& db, const std::string& table, const std::string& schema);

}  // namespace ecosim
