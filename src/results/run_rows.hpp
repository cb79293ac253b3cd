#pragma once
// The run row (and its input files) every ecosim command that writes results starts with
// (plan/run_record.hpp holds what it records).
#include <cstdint>

#include "plan/run_record.hpp"
#include "results/sqlite_db.hpp"

namespace ecosim {

// Inserts the run and its files; returns the run_id. Call inside a transaction.
std::int64_t insert_run(SqliteDb& db, const RunRecord& run);

}  // namespace ecosim
