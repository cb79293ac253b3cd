#include "support/db_dump.hpp"

#include <cstring>

#include "results/sqlite_db.hpp"

namespace ecosim::test {

std::string dump_table(const std::filesystem::path& path, const std::string& table,
                       const std::string& order_by) {
  auto db = SqliteDb::open_read_only(path);
  SqliteStatement q(db, "SELECT * FROM " + table + " ORDER BY " + order_by);
  std::string out;
  while (q.step()) {
    const int n = q.column_count();
    for (int c = 0; c < n; ++c) {
      if (q.column_name(c) == "run_id") continue;
      if (q.column_is_real(c)) {
        const double d = q.column_double(c);
        char bits[sizeof d];
        std::memcpy(bits, &d, sizeof d);
        out += std::string("f:") + std::to_string(d) + "#";
        out.append(bits, sizeof bits);
      } else if (q.column_is_null(c)) {
        out += "NULL";
      } else {
        out += q.column_text(c);
      }
      out += '|';
    }
    out += '\n';
  }
  return out;
}

long long count_rows(const std::filesystem::path& path, const std::string& sql) {
  auto db = SqliteDb::open_read_only(path);
  SqliteStatement q(db, sql);
  return q.step() ? q.column_int(0) : -1;
}

}  // namespace ecosim::test
