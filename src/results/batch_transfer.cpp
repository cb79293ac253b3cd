#include "results/batch_transfer.hpp"

#include "results/results_schema.hpp"
#include "results/row_copy.hpp"
#include "util/errors.hpp"

namespace ecosim {

SqliteDb open_results_in_memory() {
  SqliteDb db = SqliteDb::open_memory("(episode batch)");
  ensure_results_schema(db);
  return db;
}

std::int64_t ingest_batch(SqliteDb& out, const std::string& bytes,
                          const std::vector<std::int64_t>& run_of_group) {
  SqliteDb batch = SqliteDb::deserialize(bytes, "(episode batch)");
  std::vector<std::int64_t> groups;
  {
    SqliteStatement q(batch, "SELECT DISTINCT run_id FROM episodes ORDER BY run_id");
    while (q.step()) groups.push_back(q.column_int(0));
  }
  SqliteTransaction tx(out);
  std::int64_t n = 0;
  for (std::int64_t g : groups) {
    if (g < 0 || g >= static_cast<std::int64_t>(run_of_group.size())) {
      throw Error("an episode batch names group " + std::to_string(g) + " of " +
                  std::to_string(run_of_group.size()));
    }
    n += copy_episode_rows(out, batch, g, run_of_group[static_cast<std::size_t>(g)]);
  }
  tx.commit();
  return n;
}

}  // namespace ecosim
