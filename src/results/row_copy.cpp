#include "results/row_copy.hpp"

#include <vector>

#include "results/results_schema.hpp"

namespace ecosim {
namespace {

std::vector<std::string> columns_of(SqliteDb& db, const std::string& table) {
  SqliteStatement q(db, "SELECT name FROM pragma_table_info(?1) ORDER BY cid");
  q.bind(1, table);
  std::vector<std::string> out;
  while (q.step()) out.push_back(q.column_text(0));
  return out;
}

}  // namespace

std::int64_t copy_rows(SqliteDb& out, SqliteDb& in, const std::string& table,
                       const std::string& key_column, std::int64_t from_id, std::int64_t to_id,
                       const std::string& remap_column,
                       const std::map<std::int64_t, std::int64_t>* remap, bool skip_key) {
  std::vector<std::string> cols = columns_of(out, table);
  if (skip_key) std::erase(cols, key_column);
  std::string list, marks;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    list += (i ? ", " : "") + cols[i];
    marks += (i ? ", ?" : "?") + std::to_string(i + 1);
  }
  SqliteStatement sel(in, "SELECT " + list + " FROM " + table + " WHERE " + key_column + " = ?1");
  sel.bind(1, from_id);
  SqliteStatement ins(out, "INSERT INTO " + table + " (" + list + ") VALUES (" + marks + ")");
  std::int64_t n = 0;
  while (sel.step()) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const int p = static_cast<int>(i) + 1;
      if (cols[i] == key_column) {
        ins.bind(p, to_id);
      } else if (remap != nullptr && cols[i] == remap_column) {
        ins.bind(p, remap->at(sel.column_int(static_cast<int>(i))));
      } else {
        ins.bind_column(p, sel, static_cast<int>(i));
      }
    }
    ins.run();
    ++n;
  }
  return n;
}

std::string insert_select_sql(SqliteDb& db, const std::string& table, const std::string& schema) {
  std::string cols, values;
  for (const std::string& c : columns_of(db, table)) {
    cols += (cols.empty() ? "" : ", ") + c;
    values += (values.empty() ? "" : ", ") + (c == "run_id" ? std::string("?2") : c);
  }
  return "INSERT INTO main." + table + " (" + cols + ") SELECT " + values + " FROM " + schema +
         "." + table + " WHERE run_id = ?1";
}

std::int64_t copy_episode_rows(SqliteDb& out, SqliteDb& in, std::int64_t from_run,
                               std::int64_t to_run) {
  const std::int64_t n = copy_rows(out, in, "episodes", "run_id", from_run, to_run);
  for (const char* t : kEpisodeRowTables) {
    copy_rows(out, in, t, "run_id", from_run, to_run);
  }
  return n;
}

}  // namespace ecosim
