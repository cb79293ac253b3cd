#pragma once
// Episodes run in another process (an MPI rank) travel to the process that owns the results
// database as the bytes of an in-memory results database: the worker writes them with the same
// code as any run (ResultsSink), under run ids that stand for groups (a campaign's cells), and the
// owner copies them into the real runs. No second format to keep in step with the schema.
#include <cstdint>
#include <string>
#include <vector>

#include "results/sqlite_db.hpp"

namespace ecosim {

// An empty results database in memory (the schema, no runs rows: foreign keys are off).
SqliteDb open_results_in_memory();
// Copies every group g of a batch into run `run_of_group[g]` of `out`, in one transaction (an
// episode already stored there is an error: nothing of the batch is kept). Returns the episodes.
std::int64_t ingest_batch(SqliteDb& out, const std::string& bytes,
                          const std::vector<std::int64_t>& run_of_group);

}  // namespace ecosim
