#include "results/batch_transfer.hpp"

#include <string_view>
#include <vector>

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
  // Attached to the output's connection, the batch is copied by SQLite itself (INSERT ... SELECT),
  // several times faster than row by row through bound values: this is rank 0's ingest ceiling.
  out.attach_serialized("batch", bytes);
  struct Detach {
    SqliteDb& db;
    ~Detach() {
      try {
        db.exec("DETACH DATABASE batch");
      } catch (...) {  // nothing more can be done while unwinding
      }
    }
  } detach{out};
  std::vector<std::int64_t> groups;
  {
    SqliteStatement q(out, "SELECT DISTINCT run_id FROM batch.episodes ORDER BY run_id");
    while (q.step()) groups.push_back(q.column_int(0));
  }
  for (std::int64_t g : groups) {
    if (g < 0 || g >= static_cast<std::int64_t>(run_of_group.size())) {
      throw Error("an episode batch names group " + std::to_string(g) + " of " +
                  std::to_string(run_of_group.size()));
    }
  }
  std::int64_t n = 0;
  {
    SqliteTransaction tx(out);
    std::vector<const char*> tables{"episodes"};
    tables.insert(tables.end(), std::begin(kEpisodeRowTables), std::end(kEpisodeRowTables));
    for (const char* t : tables) {
      SqliteStatement copy(out, insert_select_sql(out, t, "batch"));
      for (std::int64_t g : groups) {
        copy.bind(1, g).bind(2, run_of_group[static_cast<std::size_t>(g)]);
        copy.run();
        if (std::string_view(t) == "episodes") n += out.changes();
      }
    }
    tx.commit();
  }
  return n;
}

}  // namespace ecosim
