// Rank 0's ingest ceiling: how many episodes per second the owner of the results database can
// take in from other MPI ranks when none of them simulates. Synthetic batches are made from the
// episodes of a real results database (its episodes and collisions rows, renumbered so that no
// two batches share an episode), serialized as the ranks send them (src/results/batch_transfer),
// then deserialized and committed into a fresh file database by ingest_batch, one transaction per
// batch, exactly as rank 0 does; only that part is timed.
//
//   build/release/bench/ingest_bench --from RESULTS.db [--batch 512] [--batches 50] [--reps 3]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "results/batch_transfer.hpp"
#include "results/results_schema.hpp"
#include "results/sqlite_db.hpp"

namespace {

struct Options {
  std::string from;
  int batch = 512, batches = 50, reps = 3;
};

// Batches of `n` episodes each, episode numbers b*n .. b*n+n-1, all of group 0, built from the
// template's episodes (cycled) by SQL on an in-memory results database.
std::vector<std::string> make_batches(const Options& o) {
  std::vector<std::string> out;
  for (int b = 0; b < o.batches; ++b) {
    ecosim::SqliteDb db = ecosim::open_results_in_memory();
    db.exec("ATTACH DATABASE '" + o.from + "' AS t");
    const std::string offset = std::to_string(b * o.batch);
    const std::string n = std::to_string(o.batch);
    // The first n episodes of the template (in key order, any runs), renumbered.
    db.exec(
        "CREATE TEMP TABLE pick AS SELECT run_id AS r, episode AS e, (row_number() OVER (ORDER "
        "BY run_id, episode)) - 1 AS i FROM t.episodes ORDER BY run_id, episode LIMIT " +
        n);
    db.exec(
        "INSERT INTO main.episodes SELECT x.* FROM t.episodes x JOIN pick p ON x.run_id = "
        "p.r AND x.episode = p.e");
    db.exec(
        "INSERT INTO main.collisions SELECT c.* FROM t.collisions c JOIN pick p ON "
        "c.run_id = p.r AND c.episode = p.e");
    db.exec("UPDATE main.collisions SET episode = " + offset +
            " + (SELECT i FROM pick WHERE "
            "pick.r = collisions.run_id AND pick.e = collisions.episode), run_id = 0");
    db.exec("UPDATE main.episodes SET episode = " + offset +
            " + (SELECT i FROM pick WHERE "
            "pick.r = episodes.run_id AND pick.e = episodes.episode), run_id = 0");
    db.exec("DROP TABLE temp.pick; DETACH DATABASE t");
    out.push_back(db.serialize());
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Rank 0's ingest ceiling: episodes/s committed from serialized batches"};
  app.add_option("--from", o.from, "A results database whose episodes serve as templates")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--batch", o.batch, "Episodes per batch (default 512, the most rank 0 hands out)")
      ->check(CLI::PositiveNumber);
  app.add_option("--batches", o.batches, "Batches per repetition (default 50)")
      ->check(CLI::PositiveNumber);
  app.add_option("--reps", o.reps, "Repetitions; the median is shown (default 3)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const std::vector<std::string> batches = make_batches(o);
  std::vector<double> rates;
  for (int r = 0; r < o.reps; ++r) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("ecosim-ingest-bench-" + std::to_string(r) + ".db");
    std::filesystem::remove(path);
    {
      ecosim::SqliteDb db = ecosim::SqliteDb::open_for_writing(path);
      ecosim::ensure_results_schema(db);
      db.exec(
          "INSERT INTO runs (run_id, kind, command_line, config_text, ecosim_version, "
          "git_revision, started_at) VALUES (1, 'eval', '', '', '', '', '')");
      const auto t0 = std::chrono::steady_clock::now();
      std::int64_t n = 0;
      for (const std::string& b : batches) n += ecosim::ingest_batch(db, b, {1});
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rates.push_back(static_cast<double>(n) / s);
      std::printf("rep %d: %lld episodes in %.3f s: %.0f episodes/s\n", r,
                  static_cast<long long>(n), s, rates.back());
    }
    std::filesystem::remove(path);
    std::filesystem::remove(path.string() + "-wal");
    std::filesystem::remove(path.string() + "-shm");
  }
  std::sort(rates.begin(), rates.end());
  std::printf(
      "ingest ceiling: %.0f episodes/s (median of %d; batches of %d, %zu bytes each on "
      "average)\n",
      rates[rates.size() / 2], o.reps, o.batch, batches.empty() ? 0 : batches.front().size());
  return 0;
}
