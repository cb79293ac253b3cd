#pragma once
// The results database schema (docs/results-schema.md). Versioned with PRAGMA user_version;
// opening an older database upgrades it in place, a newer one is refused.
#include "results/sqlite_db.hpp"

namespace ecosim {

inline constexpr int kResultsSchemaVersion = 6;

// Creates or upgrades the schema inside one transaction.
void ensure_results_schema(SqliteDb& db);

}  // namespace ecosim
