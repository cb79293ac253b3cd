#include "results/sqlite_db.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "results/results_schema.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"

namespace ecosim {

namespace {

// The first 16 bytes of every SQLite database file.
bool looks_like_sqlite(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0) return true;
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, sizeof head);
  return in.gcount() == 16 && std::memcmp(head, "SQLite format 3", 16) == 0;
}

// `path` for a file: URI: absolute, with the characters URIs reserve percent-encoded.
std::string uri_path(const std::filesystem::path& path) {
  std::string out;
  for (const char ch : std::filesystem::absolute(path).string()) {
    if (ch == '%' || ch == '?' || ch == '#' || ch == ' ') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(ch));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace

SqliteDb SqliteDb::open_for_writing(const std::filesystem::path& path) {
  require_regular_if_exists(path, "a results database");
  // Another program's file is never touched: not switched to WAL, not given our tables.
  if (!looks_like_sqlite(path)) {
    throw InputError(path.string() +
                     ": expected a results database (SQLite), found a file that is not an SQLite "
                     "database; it was left as it was");
  }
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) {
      throw Error(path.string() +
                  ": cannot create the directory for the results database: " + ec.message());
    }
  }
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  SqliteDb db(raw, path);
  if (rc != SQLITE_OK) db.fail("cannot open the results database for writing");
  // SQLite silently falls back to read-only on a write-protected file; refuse before any work.
  if (sqlite3_db_readonly(raw, "main") == 1) {
    throw Error(path.string() + ": the results database is read-only; nothing was written");
  }
  sqlite3_busy_timeout(raw, 30000);
  {
    // An ecosim database has user_version >= 1 once it has tables; one with tables and version 0
    // belongs to someone else.
    SqliteStatement v(db, "PRAGMA user_version");
    const int version = v.step() ? v.column_int(0) : 0;
    SqliteStatement t(db, "SELECT name FROM sqlite_master WHERE type = 'table' LIMIT 1");
    if (version <= 0 && t.step()) {
      throw InputError(path.string() +
                       ": expected an ecosim results database, found an SQLite database of "
                       "another schema (table '" +
                       t.column_text(0) + "'); it was left as it was");
    }
    // A newer ecosim's database is refused before anything is written to it (not even the
    // switch to WAL, which changes its bytes).
    if (version > kResultsSchemaVersion) {
      throw InputError(path.string() + ": expected a results database of schema version " +
                       std::to_string(kResultsSchemaVersion) + " or older, found version " +
                       std::to_string(version) +
                       " (written by a newer ecosim); it was left as it was");
    }
  }
  db.exec("PRAGMA journal_mode=WAL");
  db.exec("PRAGMA foreign_keys=ON");
  return db;
}

SqliteDb SqliteDb::open_read_only(const std::filesystem::path& path) {
  require_regular_if_exists(path, "a results database");
  if (!file_exists(path)) {
    throw InputError(path.string() + ": no such results database");
  }
  if (!looks_like_sqlite(path)) {
    throw InputError(path.string() +
                     ": expected a results database (SQLite), found a file that is not an SQLite "
                     "database");
  }
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  SqliteDb db(raw, path);
  if (rc != SQLITE_OK) db.fail("cannot open the results database");
  sqlite3_busy_timeout(raw, 30000);  // a writer may hold the lock
  if (sqlite3_exec(raw, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) ==
      SQLITE_OK) {
    return db;
  }
  // A WAL database needs its -shm file, which SQLite cannot create in a read-only directory. With
  // no write-ahead log left (a writer that closed checkpointed it), the main file holds
  // everything and can be read as immutable.
  std::error_code ec;
  const std::filesystem::path wal = path.string() + "-wal";
  if (std::filesystem::exists(wal, ec) && std::filesystem::file_size(wal, ec) > 0) {
    db.fail("cannot read the results database (its write-ahead log " + wal.string() +
            " is not yet merged and the directory is not writable)");
  }
  sqlite3* frozen = nullptr;
  const std::string uri = "file:" + uri_path(path) + "?immutable=1";
  const int rc2 =
      sqlite3_open_v2(uri.c_str(), &frozen, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  SqliteDb db2(frozen, path);
  if (rc2 != SQLITE_OK) db2.fail("cannot open the results database");
  return db2;
}

SqliteDb SqliteDb::open_memory(const std::string& name) {
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(":memory:", &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  SqliteDb db(raw, name);
  if (rc != SQLITE_OK) db.fail("cannot open an in-memory database");
  return db;
}

namespace {

// Hands SQLite a copy of `bytes` as the contents of schema `name` of `db`; SQLite frees it.
bool deserialize_into(sqlite3* db, const char* name, const std::string& bytes) {
  auto* copy = static_cast<unsigned char*>(sqlite3_malloc64(bytes.size() + 1));
  if (copy == nullptr) return false;
  std::copy(bytes.begin(), bytes.end(), copy);
  return sqlite3_deserialize(db, name, copy, static_cast<sqlite3_int64>(bytes.size()),
                             static_cast<sqlite3_int64>(bytes.size() + 1),
                             SQLITE_DESERIALIZE_FREEONCLOSE | SQLITE_DESERIALIZE_RESIZEABLE) ==
         SQLITE_OK;
}

}  // namespace

void SqliteDb::attach_serialized(const std::string& name, const std::string& bytes) {
  exec("ATTACH DATABASE ':memory:' AS " + name);
  if (!deserialize_into(db_, name.c_str(), bytes)) {
    const std::string msg = sqlite3_errmsg(db_);
    exec("DETACH DATABASE " + name);
    throw Error(path_.string() + ": cannot read a serialized database: " + msg);
  }
}

std::string SqliteDb::serialize() const {
  sqlite3_int64 size = 0;
  unsigned char* p = sqlite3_serialize(db_, "main", &size, 0);
  if (p == nullptr) fail("cannot serialize the database");
  std::string out(reinterpret_cast<const char*>(p), static_cast<std::size_t>(size));
  sqlite3_free(p);
  return out;
}

SqliteDb::~SqliteDb() {
  if (db_ != nullptr) sqlite3_close_v2(db_);
}

void SqliteDb::fail(const std::string& what) const {
  const char* msg = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
  throw Error(path_.string() + ": " + what + ": " + msg);
}

void SqliteDb::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err != nullptr ? err : "unknown error";
    sqlite3_free(err);
    throw Error(path_.string() + ": " + msg + " (in: " + sql.substr(0, 80) + ")");
  }
}

SqliteStatement::SqliteStatement(const SqliteDb& db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db.db_, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
    db.fail("cannot prepare '" + sql.substr(0, 80) + "'");
  }
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

SqliteStatement& SqliteStatement::bind(int i, double v) {
  if (sqlite3_bind_double(stmt_, i, v) != SQLITE_OK) db_.fail("bind failed");
  return *this;
}
SqliteStatement& SqliteStatement::bind(int i, std::int64_t v) {
  if (sqlite3_bind_int64(stmt_, i, v) != SQLITE_OK) db_.fail("bind failed");
  return *this;
}
SqliteStatement& SqliteStatement::bind(int i, std::string_view v) {
  if (sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT) !=
      SQLITE_OK) {
    db_.fail("bind failed");
  }
  return *this;
}
SqliteStatement& SqliteStatement::bind(int i, std::optional<double> v) {
  return v ? bind(i, *v) : bind_null(i);
}
SqliteStatement& SqliteStatement::bind(int i, const std::optional<std::int64_t>& v) {
  return v ? bind(i, *v) : bind_null(i);
}
SqliteStatement& SqliteStatement::bind(int i, const std::optional<std::string>& v) {
  return v ? bind(i, std::string_view(*v)) : bind_null(i);
}
SqliteStatement& SqliteStatement::bind_null(int i) {
  if (sqlite3_bind_null(stmt_, i) != SQLITE_OK) db_.fail("bind failed");
  return *this;
}

SqliteStatement& SqliteStatement::bind_column(int i, const SqliteStatement& from, int col) {
  if (sqlite3_bind_value(stmt_, i, sqlite3_column_value(from.stmt_, col)) != SQLITE_OK) {
    db_.fail("bind failed");
  }
  return *this;
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.fail("write failed");
}

void SqliteStatement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::string SqliteStatement::column_text(int i) const {
  const auto* t = sqlite3_column_text(stmt_, i);
  return t != nullptr ? reinterpret_cast<const char*>(t) : std::string();
}

SqliteTransaction::SqliteTransaction(SqliteDb& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

SqliteTransaction::~SqliteTransaction() {
  if (!done_) {
    try {
      db_.exec("ROLLBACK");
    } catch (...) {  // nothing more can be done while unwinding
    }
  }
}

void SqliteTransaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

std::int64_t SqliteDb::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
std::int64_t SqliteDb::changes() const { return sqlite3_changes64(db_); }

double SqliteStatement::column_double(int i) const { return sqlite3_column_double(stmt_, i); }
std::int64_t SqliteStatement::column_int(int i) const { return sqlite3_column_int64(stmt_, i); }
bool SqliteStatement::column_is_null(int i) const {
  return sqlite3_column_type(stmt_, i) == SQLITE_NULL;
}
bool SqliteStatement::column_is_real(int i) const {
  return sqlite3_column_type(stmt_, i) == SQLITE_FLOAT;
}
int SqliteStatement::column_count() const { return sqlite3_column_count(stmt_); }
std::string SqliteStatement::column_name(int i) const { return sqlite3_column_name(stmt_, i); }

}  // namespace ecosim
