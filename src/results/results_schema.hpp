#pragma once
// The results database schema (docs/results-schema.md). Versioned with PRAGMA user_version;
// opening an older database upgrades it in place, a newer one is refused.
#include "results/sqlite_db.hpp"

namespace ecosim {

inline constexpr int kResultsSchemaVersion = 10;

// The tables whose rows belong to an episode (run_id, episode), beside `episodes` itself: what
// copying an episode between databases copies (merge, MPI batches).
inline constexpr const char* kEpisodeRowTables[] = {"vehicle_steps", "ego_steps",    "fsm_steps",
                                                    "collisions",    "fleet_energy", "fleet_cars"};

// Creates or upgrades the schema inside one transaction.
void ensure_results_schema(SqliteDb& db);

}  // namespace ecosim
