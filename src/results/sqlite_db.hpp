#pragma once
// A thin RAII layer over the SQLite C API: a connection and prepared statements. Every failure
// throws ecosim::Error naming the database file and SQLite's message. SQLite's own header stays
// in src/results (the .cpp files): the layers above see these classes, not the C API.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace ecosim {

class SqliteDb {
 public:
  // Opens (creating if needed) a database for writing: WAL journal, foreign keys on, a busy
  // timeout for concurrent writers. Throws if the file or its directory is not writable.
  static SqliteDb open_for_writing(const std::filesystem::path& path);
  static SqliteDb open_read_only(const std::filesystem::path& path);
  // A private in-memory database (foreign keys off); `name` appears in messages.
  static SqliteDb open_memory(const std::string& name);
  // The whole database as bytes (sqlite3_serialize).
  std::string serialize() const;
  // Attaches a copy of `bytes` (made by serialize()) as schema `name` (detach with
  // exec("DETACH DATABASE name")); outside a transaction.
  void attach_serialized(const std::string& name, const std::string& bytes);

  SqliteDb(SqliteDb&& o) noexcept : db_(o.db_), path_(std::move(o.path_)) { o.db_ = nullptr; }
  SqliteDb& operator=(SqliteDb&&) = delete;
  SqliteDb(const SqliteDb&) = delete;
  ~SqliteDb();

  void exec(const std::string& sql);
  std::int64_t last_insert_rowid() const;
  std::int64_t changes() const;  // rows of the last statement
  const std::filesystem::path& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  friend class SqliteStatement;
  SqliteDb(sqlite3* db, std::filesystem::path path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_;
  std::filesystem::path path_;
};

class SqliteStatement {
 public:
  SqliteStatement(const SqliteDb& db, const std::string& sql);
  SqliteStatement(const SqliteStatement&) = delete;
  ~SqliteStatement();

  // Binds by 1-based position.
  SqliteStatement& bind(int i, double v);
  SqliteStatement& bind(int i, std::int64_t v);
  SqliteStatement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  SqliteStatement& bind(int i, std::string_view v);
  SqliteStatement& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
  SqliteStatement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  SqliteStatement& bind(int i, std::optional<double> v);
  SqliteStatement& bind(int i, const std::optional<std::int64_t>& v);
  SqliteStatement& bind(int i, const std::optional<std::string>& v);
  SqliteStatement& bind_null(int i);
  // Binds column `col` of the current row of `from` (any type, as stored).
  SqliteStatement& bind_column(int i, const SqliteStatement& from, int col);

  // Binds parameters 1, 2, 3, ... in order: `auto b = stmt.binder(); b << x << y;`.
  class Binder {
   public:
    explicit Binder(SqliteStatement& s) : s_(s) {}
    template <typename T>
    Binder& operator<<(const T& v) {
      s_.bind(next_++, v);
      return *this;
    }
    Binder& null() {
      s_.bind_null(next_++);
      return *this;
    }

   private:
    SqliteStatement& s_;
    int next_ = 1;
  };
  Binder binder() { return Binder(*this); }

  bool step();  // true while a row is available
  void run() {
    step();
    reset();
  }  // for statements without results, ready to bind again
  void reset();

  double column_double(int i) const;
  std::int64_t column_int(int i) const;
  std::string column_text(int i) const;
  bool column_is_null(int i) const;
  bool column_is_real(int i) const;
  int column_count() const;
  std::string column_name(int i) const;

 private:
  const SqliteDb& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT; rolls back unless commit() was called.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteDb& db);
  SqliteTransaction(const SqliteTransaction&) = delete;
  ~SqliteTransaction();
  void commit();

 private:
  SqliteDb& db_;
  bool done_ = false;
};

}  // namespace ecosim
