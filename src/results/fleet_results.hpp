#pragma once
// The fleet's energy of an episode into the results database (issue 23): per group (the ego and
// every car, the ego, the cars, each level with cars) its vehicles, distance, battery energy and
// MPGe in fleet_energy; per car, when every step is recorded, in fleet_cars
// (docs/results-schema.md).
#include <cstdint>

#include "episode/episode_result.hpp"
#include "results/sqlite_db.hpp"

namespace ecosim {

// Nothing when the episode did not count the fleet (fleet.energy off).
void insert_fleet_energy(SqliteDb& db, std::int64_t run_id, const EpisodeResult& e, bool per_car);

}  // namespace ecosim
