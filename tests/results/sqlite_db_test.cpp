// Opening results databases: another program's file is left untouched, and a finished WAL
// database reads in a read-only directory (issue 12, items 7 and 10).
#include "results/sqlite_db.hpp"

#include <sqlite3.h>
#include <sys/stat.h>

#include "results/results_schema.hpp"
#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "support/unprivileged.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

TEST(SqliteDb, AFileThatIsNotSqliteIsLeftAsItWas) {
  test::TempDir dir;
  const auto f = dir.write("notes.txt", "my notes, not a database\n");
  EXPECT_THROW_MSG(SqliteDb::open_for_writing(f), InputError,
                   HasSubstr("notes.txt: expected a results database (SQLite), found a file that "
                             "is not an SQLite database"));
  EXPECT_EQ(read_text_file(f), "my notes, not a database\n");
}

TEST(SqliteDb, ADatabaseOfAnotherSchemaIsLeftAsItWas) {
  test::TempDir dir;
  const auto f = dir.path() / "other.db";
  {
    sqlite3* raw = nullptr;
    sqlite3_open(f.c_str(), &raw);
    sqlite3_exec(raw, "CREATE TABLE foo(a); INSERT INTO foo VALUES (1)", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
  }
  const std::string before = read_text_file(f);
  EXPECT_THROW_MSG(SqliteDb::open_for_writing(f), InputError,
                   HasSubstr("found an SQLite database of another schema (table 'foo')"));
  EXPECT_EQ(read_text_file(f), before);  // not switched to WAL, no tables added
}

TEST(SqliteDb, AWalDatabaseReadsInAReadOnlyDirectory) {
  test::TempDir dir;
  const auto sub = dir.path() / "ro";
  std::filesystem::create_directory(sub);
  const auto f = sub / "r.db";
  {
    SqliteDb db = SqliteDb::open_for_writing(f);  // WAL
    db.exec("PRAGMA user_version = 4");
    db.exec("CREATE TABLE t(a); INSERT INTO t VALUES (1), (2)");
  }
  chmod(f.c_str(), 0444);
  chmod(sub.c_str(), 0555);
  const int code = test::run_unprivileged([&] {
    try {
      SqliteDb db = SqliteDb::open_read_only(f);
      SqliteStatement s(db, "SELECT count(*) FROM t");
      return s.step() && s.column_int(0) == 2 ? 0 : 1;
    } catch (const Error&) {
      return 2;
    }
  });
  chmod(sub.c_str(), 0755);
  EXPECT_EQ(code, 0) << "1: wrong rows; 2: could not read";
}

// Issue 19: a FIFO named as a database blocked forever; a text file read as one said "write
// failed".
TEST(SqliteDb, AFifoOrATextFileIsNotOpenedAsADatabase) {
  test::TempDir dir;
  const auto fifo = dir.path() / "db.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_THROW_MSG(
      SqliteDb::open_for_writing(fifo), InputError,
      HasSubstr("db.fifo: expected a regular file (a results database), found a FIFO"));
  EXPECT_THROW_MSG(SqliteDb::open_read_only(fifo), InputError, HasSubstr("found a FIFO"));
  const auto text = dir.write("t.txt", "text\n");
  EXPECT_THROW_MSG(SqliteDb::open_read_only(text), InputError,
                   HasSubstr("t.txt: expected a results database (SQLite)"));
}

// Issue 19: a column dropped by hand made every run fail at its first insert, after its run row
// was written; it is refused before, and a dropped view (it holds no data) is made anew.
TEST(SqliteDb, ADatabaseMissingAColumnIsRefusedBeforeAnyWriteAndViewsAreMadeAnew) {
  test::TempDir dir;
  const auto f = dir.path() / "r.db";
  {
    SqliteDb db = SqliteDb::open_for_writing(f);
    ensure_results_schema(db);
    db.exec("DROP VIEW cell_metrics");
    ensure_results_schema(db);
    SqliteStatement v(db, "SELECT count(*) FROM sqlite_master WHERE name = 'cell_metrics'");
    ASSERT_TRUE(v.step());
    EXPECT_EQ(v.column_int(0), 1);
    db.exec(
        "DROP VIEW cell_metrics; DROP VIEW cell_sums; DROP VIEW cell_episodes; "
        "ALTER TABLE episodes DROP COLUMN mpge");
  }
  SqliteDb db = SqliteDb::open_for_writing(f);
  EXPECT_THROW_MSG(
      ensure_results_schema(db), InputError,
      HasSubstr("r.db: expected results schema " + std::to_string(kResultsSchemaVersion) +
                "'s column episodes.mpge, found none"));
}

}  // namespace
}  // namespace ecosim
