#include "results/stored_episode.hpp"

#include <cstdio>

#include "results/sqlite_db.hpp"
#include "util/binary_io.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {

std::string crc_text(const std::string& s) {
  char b[16];
  std::snprintf(b, sizeof b, "%08x", crc32_of(s.data(), s.size()));
  return b;
}

}  // namespace

StoredEpisode load_stored_episode(const std::filesystem::path& path, std::int64_t run_id,
                                  int episode) {
  SqliteDb db = SqliteDb::open_read_only(path);
  const std::string where = path.string() + ": ";
  StoredEpisode e;
  e.episode = episode;
  {
    SqliteStatement q(db,
                      "SELECT e.run_id, e.steps, e.steps_recorded, e.policy, e.collision_kind, "
                      "e.collision_time_s FROM episodes e "
                      "WHERE e.episode = ?1 AND (?2 = 0 OR e.run_id = ?2) "
                      "ORDER BY e.steps_recorded DESC, e.run_id DESC LIMIT 1");
    q.bind(1, episode).bind(2, run_id);
    if (!q.step()) {
      throw InputError(where + "no episode " + std::to_string(episode) +
                       (run_id ? " in run " + std::to_string(run_id) : std::string(" in any run")) +
                       " (ecosim episodes lists them)");
    }
    e.run_id = q.column_int(0);
    e.steps = static_cast<int>(q.column_int(1));
    if (q.column_int(2) == 0) {
      throw InputError(where + "episode " + std::to_string(episode) + " of run " +
                       std::to_string(e.run_id) +
                       " was recorded without steps (record.steps: none); rerun it with "
                       "--record all to replay it");
    }
    e.policy = q.column_text(3);
    if (!q.column_is_null(4)) {
      e.collision_kind = q.column_text(4);
      e.collision_time_s = q.column_double(5);
    }
  }
  {
    SqliteStatement f(db,
                      "SELECT role, path, content FROM run_files WHERE run_id = ?1 AND role LIKE "
                      "'scenario:%' ORDER BY role");
    f.bind(1, e.run_id);
    while (f.step()) {
      const std::filesystem::path p = f.column_text(1);
      const std::string recorded = f.column_text(2);
      if (!file_exists(p)) {
        throw InputError(where + "run " + std::to_string(e.run_id) + " used the scenario file " +
                         p.string() + ", which is missing");
      }
      const std::string now = read_text_file(p);
      if (now != recorded) {
        throw InputError(where + "the scenario file " + p.string() + " differs from the one run " +
                         std::to_string(e.run_id) + " used (CRC-32 " + crc_text(now) +
                         ", recorded " + crc_text(recorded) + ")");
      }
      if (f.column_text(0) == "scenario:0") e.sumocfg = p;
    }
    if (e.sumocfg.empty()) {
      throw InputError(where + "run " + std::to_string(e.run_id) + " names no scenario files");
    }
  }
  e.poses.assign(static_cast<std::size_t>(e.steps) + 1, {});
  SqliteStatement s(db,
                    "SELECT step, vehicle, level, x, y, angle, edge, lane, ring_pos_m, speed_mps "
                    "FROM vehicle_steps WHERE run_id = ?1 AND episode = ?2 ORDER BY step, vehicle");
  s.bind(1, e.run_id).bind(2, episode);
  while (s.step()) {
    const auto step = static_cast<std::size_t>(s.column_int(0));
    if (step >= e.poses.size()) continue;
    e.poses[step].push_back({static_cast<int>(s.column_int(1)), static_cast<int>(s.column_int(2)),
                             s.column_double(3), s.column_double(4), s.column_double(5),
                             s.column_text(6), static_cast<int>(s.column_int(7)),
                             s.column_double(8), s.column_double(9)});
  }
  if (e.poses[0].empty())
    throw InputError(where + "episode " + std::to_string(episode) + " has no step rows");
  return e;
}

}  // namespace ecosim
