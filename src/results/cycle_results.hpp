#pragma once
#include <cstdint>

#include "powertrain/cycle_simulation.hpp"
#include "results/run_rows.hpp"

namespace ecosim {

// Writes a run row, its input files, the cycle summary and the per-step trace in one
// transaction: either all of it is stored or none. Returns the run_id.
std::int64_t write_cycle_results(SqliteDb& db, const RunRecord& run, const std::string& vehicle,
                                 const DriveCycle& cycle, const CycleResult& result);

}  // namespace ecosim
