#pragma once
// A recorded episode read back from a results database, with the scenario files its run used.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ecosim {

struct StoredPose {
  int vehicle;
  int level;  // -1 ego, else 0, 1, 2
  double x, y, angle;
  std::string edge;
  int lane;
  double ring_pos_m;
  double speed_mps;
};

struct StoredEpisode {
  std::int64_t run_id = 0;
  int episode = 0;
  int steps = 0;
  std::filesystem::path sumocfg;
  std::vector<std::vector<StoredPose>> poses;  // poses[step], step 0..steps
  std::string policy, collision_kind;
  double collision_time_s = -1;
};

// Reads run `run_id` (or, if 0, the newest run that holds `episode` with its steps recorded, else
// the newest that holds it; of any kind: run, eval, train) and checks that the scenario files named
// in the run row still exist with the recorded contents. Throws InputError naming the database, the
// episode or the file: episode not found, recorded without steps, scenario file missing or
// different (CRC-32).
StoredEpisode load_stored_episode(const std::filesystem::path& db, std::int64_t run_id,
                                  int episode);

}  // namespace ecosim
