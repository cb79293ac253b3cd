// The fleet's energy in the results database (issue 23): the groups' sums in fleet_energy, the
// per-car rows only when every step is recorded, and the cell_fleet view's ratio and interval,
// worked out by hand.
#include "results/fleet_results.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "powertrain/bev_powertrain.hpp"
#include "results/episode_results.hpp"
#include "results/results_schema.hpp"
#include "support/temp_dir.hpp"

namespace ecosim {
namespace {

constexpr double kGamma = 33.705 * 3.6e6 / 1609.344;  // MPGe per (m / J)

std::int64_t insert_run(SqliteDb& db) {
  db.exec(
      "INSERT INTO runs (kind, run_key, command_line, config_text, ecosim_version, git_revision, "
      "sumo_version, seed, started_at) VALUES ('eval', 'k', 'ecosim eval c.yaml', 'seed: 1\n', "
      "'0.1', 'abc', 'SUMO 1.15.0', 1, '2026-01-01T00:00:00.000Z')");
  return db.last_insert_rowid();
}

EpisodeResult episode(int k, double scale) {
  EpisodeResult e;
  e.spec.index = k;
  e.spec.cars = 3;
  e.spec.levels = {kEgoLevel, 0, 1, 1};
  e.steps = 200;
  e.distance_m = 4000 * scale;
  e.energy_j = 2e6 * scale;
  e.fleet_counted = true;
  e.car_energy = {{0, 3000 * scale, 1e6 * scale, std::nullopt},
                  {1, 1000, 1e6, 57},
                  {1, 5000 * scale, 3e6 * scale, std::nullopt}};
  return e;
}

double column(SqliteDb& db, const std::string& sql) {
  SqliteStatement q(db, sql);
  EXPECT_TRUE(q.step()) << sql;
  return q.column_double(0);
}

// A fresh results database with one run, and the configuration its episodes are written with.
class FleetResults : public ::testing::Test {
 protected:
  test::TempDir dir;
  SqliteDb db = open();
  std::int64_t run = insert_run(db);
  ExperimentConfig c;

 private:
  SqliteDb open() {
    SqliteDb d = SqliteDb::open_for_writing(dir.path() / "r.db");
    ensure_results_schema(d);
    return d;
  }
};

TEST_F(FleetResults, TheGroupsAreTheSumsOfTheirVehicles) {
  write_episode(db, run, c, episode(0, 1), /*steps_recorded=*/false);
  const std::string at = " FROM fleet_energy WHERE episode = 0 AND fleet = ";
  EXPECT_EQ(column(db, "SELECT count(*) FROM fleet_energy"), 5);  // all, ego, cars, level0, 1
  EXPECT_EQ(column(db, "SELECT vehicles" + at + "'all'"), 4);
  EXPECT_EQ(column(db, "SELECT removed" + at + "'all'"), 1);
  EXPECT_EQ(column(db, "SELECT distance_m" + at + "'all'"), 4000 + 3000 + 1000 + 5000);
  EXPECT_EQ(column(db, "SELECT energy_j" + at + "'all'"), 2e6 + 1e6 + 1e6 + 3e6);
  EXPECT_DOUBLE_EQ(column(db, "SELECT mpge" + at + "'all'"), kGamma * 13000 / 7e6);
  EXPECT_EQ(column(db, "SELECT vehicles" + at + "'level1'"), 2);
  EXPECT_EQ(column(db, "SELECT removed" + at + "'level1'"), 1);
  EXPECT_EQ(column(db, "SELECT energy_j" + at + "'level1'"), 4e6);
  EXPECT_EQ(column(db, "SELECT energy_j" + at + "'ego'"), 2e6);
  EXPECT_EQ(column(db, "SELECT vehicles" + at + "'cars'"), 3);
  EXPECT_EQ(column(db, "SELECT energy_j" + at + "'cars'"), 1e6 + 1e6 + 3e6);
  EXPECT_EQ(column(db, "SELECT count(*) FROM fleet_energy WHERE fleet = 'level2'"), 0);
  EXPECT_EQ(column(db, "SELECT count(*) FROM fleet_cars"), 0);  // steps not recorded

  write_episode(db, run, c, episode(1, 1), /*steps_recorded=*/true);
  EXPECT_EQ(column(db, "SELECT count(*) FROM fleet_cars WHERE episode = 1"), 3);
  EXPECT_EQ(column(db, "SELECT removed_step FROM fleet_cars WHERE episode = 1 AND vehicle = 2"),
            57);
  EXPECT_EQ(column(db, "SELECT count(*) FROM fleet_cars WHERE removed_step IS NULL"), 2);

  EpisodeResult ego_only = episode(2, 1);
  ego_only.fleet_counted = false;
  write_episode(db, run, c, ego_only, false);
  EXPECT_EQ(column(db, "SELECT count(*) FROM fleet_energy WHERE episode = 2"), 0);
}

TEST_F(FleetResults, TheCellsFleetMpgeIsTheRatioOfTotalsWithItsDeltaMethodInterval) {
  write_episode(db, run, c, episode(0, 1), false);
  write_episode(db, run, c, episode(1, 2), false);
  write_episode(db, run, c, episode(2, 3), false);  // beyond the cell's 2 episodes: not counted
  db.exec(
      "INSERT INTO campaigns (name, campaign_key, file, file_text, command_line, "
      "episodes_per_cell, started_at) VALUES ('c', 'k', 'c.yaml', 'name: c\n', 'ecosim eval', 2, "
      "'2026-01-01T00:00:00.000Z')");
  db.exec(
      "INSERT INTO campaign_cells (campaign_id, position, policy, environment, cars, run_id, "
      "episodes) VALUES (1, 0, 'p', 'mix', 3, " +
      std::to_string(run) + ", 2)");
  // Episode 0: d = 13000, e = 7e6; episode 1: d = 4000*2 + 3000*2 + 1000 + 5000*2 = 25000,
  // e = 4e6 + 2e6 + 1e6 + 6e6 = 13e6.
  const double d0 = 13000, e0 = 7e6, d1 = 25000, e1 = 13e6;
  const double r = (d0 + d1) / (e0 + e1);
  const double var = (std::pow(d0 - r * e0, 2) + std::pow(d1 - r * e1, 2)) / (2 - 1) / 2;
  const double half = 1.959963984540054 * kGamma * std::sqrt(var) / ((e0 + e1) / 2);
  const std::string at = " FROM cell_fleet WHERE fleet = 'all'";
  EXPECT_EQ(column(db, "SELECT episodes" + at), 2);
  EXPECT_DOUBLE_EQ(column(db, "SELECT mpge" + at), kGamma * r);
  EXPECT_NEAR(column(db, "SELECT mpge_half" + at), half, 1e-9 * half);
  EXPECT_GT(half, 0);
  EXPECT_DOUBLE_EQ(column(db, "SELECT mpge FROM cell_fleet WHERE fleet = 'ego'"),
                   kGamma * 12000 / 6e6);
}

}  // namespace
}  // namespace ecosim
