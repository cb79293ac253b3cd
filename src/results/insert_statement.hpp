#pragma once
// An INSERT with named columns: `InsertStatement ins(db, "t", {"a", "b"}); ins.set("a", 1)
// .set("b", x).insert();`. Every column must be set once per row (checked), so that a column added
// to the table and the list but forgotten in the writer is an error, not a silent NULL.
#include <string>
#include <vector>

#include "results/sqlite_db.hpp"

namespace ecosim {

class InsertStatement {
 public:
  InsertStatement(SqliteDb& db, const std::string& table, std::vector<std::string> columns,
                  const std::string& verb = "INSERT");

  template <typename T>
  InsertStatement& set(std::string_view column, const T& value) {
    stmt_.bind(index_of(column), value);
    return *this;
  }
  InsertStatement& set_null(std::string_view column) {
    stmt_.bind_null(index_of(column));
    return *this;
  }
  // Inserts the row (all columns set) and clears the bindings for the next one.
  void insert();

 private:
  int index_of(std::string_view column);  // 1-based; marks the column as set

  std::string table_;
  std::vector<std::string> columns_;
  std::vector<char> set_;
  SqliteStatement stmt_;
};

}  // namespace ecosim
