#include "results/insert_statement.hpp"

#include "util/errors.hpp"

namespace ecosim {
namespace {

std::string insert_sql(const std::string& verb, const std::string& table,
                       const std::vector<std::string>& columns) {
  std::string names, values;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    names += (i ? ", " : "") + columns[i];
    values += (i ? ", ?" : "?") + std::to_string(i + 1);
  }
  return verb + " INTO " + table + " (" + names + ") VALUES (" + values + ")";
}

}  // namespace

InsertStatement::InsertStatement(SqliteDb& db, const std::string& table,
                                 std::vector<std::string> columns, const std::string& verb)
    : table_(table),
      columns_(std::move(columns)),
      set_(columns_.size(), 0),
      stmt_(db, insert_sql(verb, table, columns_)) {}

int InsertStatement::index_of(std::string_view column) {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == column) {
      set_[i] = 1;
      return static_cast<int>(i) + 1;
    }
  }
  throw Error("internal: " + table_ + " has no column '" + std::string(column) +
              "' in this statement");
}

void InsertStatement::insert() {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (!set_[i]) throw Error("internal: " + table_ + "." + columns_[i] + " was not set");
  }
  stmt_.run();
  set_.assign(columns_.size(), 0);
}

}  // namespace ecosim
