// The campaign rows and the cell_metrics view, on episodes written by hand with plain SQL so that
// every number can be worked out by hand (the arithmetic is in the test).
#include "results/campaign_records.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "results/results_schema.hpp"
#include "support/temp_dir.hpp"

namespace ecosim {
namespace {

constexpr double kZ = 1.959963984540054;

std::string sql_number(std::optional<double> v) {
  if (!v) return "NULL";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", *v);
  return b;
}

std::int64_t insert_run(SqliteDb& db, const std::string& key) {
  db.exec(
      "INSERT INTO runs (kind, run_key, command_line, config_text, ecosim_version, git_revision, "
      "sumo_version, seed, started_at) VALUES ('eval', '" +
      key +
      "', 'ecosim eval c.yaml', 'seed: 1\n', '0.1', 'abc', 'SUMO 1.15.0', 1, "
      "'2026-01-01T00:00:00.000Z')");
  return db.last_insert_rowid();
}

std::int64_t insert_campaign(SqliteDb& db, const std::string& key) {
  db.exec(
      "INSERT INTO campaigns (name, campaign_key, file, file_text, command_line, "
      "episodes_per_cell, started_at) VALUES ('c', '" +
      key + "', 'c.yaml', 'name: c\n', 'ecosim eval c.yaml', 10, '2026-01-01T00:00:00.000Z')");
  return db.last_insert_rowid();
}

void insert_cell(SqliteDb& db, std::int64_t campaign, int position, const std::string& policy,
                 const std::string& env, int cars, std::int64_t run, int episodes) {
  db.exec(
      "INSERT INTO campaign_cells (campaign_id, position, policy, environment, cars, run_id, "
      "episodes) VALUES (" +
      std::to_string(campaign) + ", " + std::to_string(position) + ", '" + policy + "', '" + env +
      "', " + std::to_string(cars) + ", " + std::to_string(run) + ", " + std::to_string(episodes) +
      ")");
}

struct Ep {
  int episode;
  bool hit;  // an ego collision
  int lane_changes;
  std::optional<double> mpge;
  double speed;
};

// One episodes row with every NOT NULL column filled; an ego collision at step 5 if `hit`.
void insert_episode(SqliteDb& db, std::int64_t run, const Ep& e) {
  const std::string hit = e.hit ? "5, 5.0, 'rear_end'" : "NULL, NULL, NULL";
  db.exec(
      "INSERT INTO episodes (run_id, episode, run_seed, policy, traffic, cars, cars_level0, "
      "cars_level1, cars_level2, steps, soc_start_pct, soc_end_pct, distance_m, energy_j, mpge, "
      "mean_speed_mps, ego_lane_changes, lane_changes_total, collision_step, collision_time_s, "
      "collision_kind, collisions, sumo_only_collisions, diag_steps, "
      "diag_motor_torque_saturated, diag_brake_torque_saturated, diag_regen_torque_limited, "
      "diag_off_map_motor_envelope, diag_off_map_efficiency, diag_off_map_regen_fraction, "
      "diag_off_map_ocv, reward_c, reward_v, reward_h, reward_u, reward_e, reward_r1, reward_r2, "
      "reward_r, steps_recorded, fsm_steps_a, fsm_steps_c, fsm_steps_l, fsm_steps_r, "
      "fsm_steps_p) VALUES (" +
      std::to_string(run) + ", " + std::to_string(e.episode) +
      ", 1, 'random', 'mix 1/0/0; level0/level0/level0', 10, 10, 0, 0, 30, 50, 49, 600, 1e6, " +
      sql_number(e.mpge) + ", " + sql_number(e.speed) + ", " + std::to_string(e.lane_changes) +
      ", " + std::to_string(e.lane_changes) + ", " + hit + ", " + (e.hit ? "1" : "0") +
      ", 0, 30, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, NULL, NULL, NULL, NULL, NULL)");
}

void insert_collision(SqliteDb& db, std::int64_t run, int episode, int a, int b,
                      const char* problem_scenario) {
  db.exec(
      "INSERT INTO collisions (run_id, episode, step, time_s, vehicle_a, vehicle_b, kind, lane, "
      "sumo_reported, problem_scenario) VALUES (" +
      std::to_string(run) + ", " + std::to_string(episode) + ", 5, 5.0, " + std::to_string(a) +
      ", " + std::to_string(b) + ", 'rear_end', 1, 1, " +
      (problem_scenario ? "'" + std::string(problem_scenario) + "'" : std::string("NULL")) + ")");
}

// The Wilson score interval in %, the textbook formula.
std::pair<double, double> wilson_pct(double k, double n) {
  const double p = k / n, z2 = kZ * kZ;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = kZ * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  return {100 * (centre - half), 100 * (centre + half)};
}

// The mean and the half width z s / sqrt(n) with the sample standard deviation s.
std::pair<double, double> mean_half(const std::vector<double>& x) {
  double sum = 0;
  for (double v : x) sum += v;
  const double n = static_cast<double>(x.size()), mean = sum / n;
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return {mean, kZ * std::sqrt(ss / (n - 1)) / std::sqrt(n)};
}

// A database with one campaign of four cells (inserted out of order):
//   position 0, (av, mix, 10): run A, 10 episodes planned, 12 stored: episodes 1, 4 and 7 end in
//     an ego collision, 4's is an overtake cut; 10 and 11 lie beyond the plan (and would change
//     every number);
//   position 1, (av, mix, 0): run B, 10 planned, 10 stored, no collision;
//   position 2, (fsm, mix, 10): run C, 3 planned, 1 stored, with a collision;
//   position 3, (fsm, mix, 0): run D, 5 planned, none stored (not in the view).
struct Fixture {
  test::TempDir dir;
  SqliteDb db = SqliteDb::open_for_writing(dir.path() / "r.db");
  std::int64_t campaign = 0, run_a = 0, run_b = 0, run_c = 0, run_d = 0;
  std::vector<Ep> a;

  Fixture() {
    ensure_results_schema(db);
    run_a = insert_run(db, "a");
    run_b = insert_run(db, "b");
    run_c = insert_run(db, "c");
    run_d = insert_run(db, "d");
    campaign = insert_campaign(db, "key 1");
    insert_cell(db, campaign, 3, "fsm", "mix", 0, run_d, 5);
    insert_cell(db, campaign, 2, "fsm", "mix", 10, run_c, 3);
    insert_cell(db, campaign, 0, "av", "mix", 10, run_a, 10);
    insert_cell(db, campaign, 1, "av", "mix", 0, run_b, 10);
    a = {{0, false, 0, 100, 20.0},  {1, true, 1, std::nullopt, 18.0},
         {2, false, 2, 110, 21.0},  {3, false, 3, 120, 22.5},
         {4, true, 4, 130, 19.0},   {5, false, 0, std::nullopt, 20.5},
         {6, false, 1, 140, 23.0},  {7, true, 2, 150, 17.5},
         {8, false, 3, 160, 24.0},  {9, false, 4, 170, 22.0},
         {10, true, 50, 1000, 1.0}, {11, true, 60, 2000, 2.0}};
    for (const Ep& e : a) insert_episode(db, run_a, e);
    insert_collision(db, run_a, 1, 0, 3, "none");
    insert_collision(db, run_a, 4, 0, 2, "overtake_cut");
    insert_collision(db, run_a, 7, 0, 5, "none");
    // A collision between two other cars does not make the ego's a problem scenario.
    insert_collision(db, run_a, 7, 2, 4, "outer_lanes_into_middle");
    insert_collision(db, run_a, 10, 0, 1, "outer_lanes_into_middle");
    for (int k = 0; k < 10; ++k) {
      insert_episode(db, run_b, {k, false, k % 2, 100.0 + k, 25.0});
    }
    insert_episode(db, run_c, {0, true, 3, 90, 15.0});
    insert_collision(db, run_c, 0, 0, 1, "outer_lanes_into_middle");
  }
};

TEST(CellMetrics, CountsRatesAndWilsonIntervals) {
  Fixture f;
  const auto cells = read_cell_metrics(f.db, f.campaign);
  ASSERT_EQ(cells.size(), 3u);
  const CellMetrics& m = cells[0];
  EXPECT_EQ(m.policy, "av");
  EXPECT_EQ(m.environment, "mix");
  EXPECT_EQ(m.cars, 10);
  EXPECT_EQ(m.episodes_planned, 10);
  EXPECT_EQ(m.episodes, 10);  // episodes 10 and 11 are beyond the plan
  EXPECT_EQ(m.ego_collisions, 3);
  EXPECT_EQ(m.ego_collisions_filtered, 2);  // the overtake cut is filtered out
  EXPECT_DOUBLE_EQ(m.collision_rate_pct, 30.0);
  const auto [lo, hi] = wilson_pct(3, 10);
  EXPECT_NEAR(m.collision_rate_lo_pct, lo, 1e-9);
  EXPECT_NEAR(m.collision_rate_hi_pct, hi, 1e-9);
  // The known value for 3 of 10.
  EXPECT_EQ(std::round(m.collision_rate_lo_pct * 100) / 100, 10.78);
  EXPECT_EQ(std::round(m.collision_rate_hi_pct * 100) / 100, 60.32);
  EXPECT_DOUBLE_EQ(m.collision_rate_filtered_pct, 20.0);
  const auto [flo, fhi] = wilson_pct(2, 10);
  EXPECT_NEAR(m.collision_rate_filtered_lo_pct, flo, 1e-9);
  EXPECT_NEAR(m.collision_rate_filtered_hi_pct, fhi, 1e-9);
  EXPECT_EQ(std::round(m.collision_rate_filtered_lo_pct * 100) / 100, 5.67);
  EXPECT_EQ(std::round(m.collision_rate_filtered_hi_pct * 100) / 100, 50.98);
}

TEST(CellMetrics, MeansAndNormalIntervals) {
  Fixture f;
  const auto cells = read_cell_metrics(f.db, f.campaign);
  ASSERT_EQ(cells.size(), 3u);
  const CellMetrics& m = cells[0];
  // Lane changes 0 1 2 3 4 0 1 2 3 4: mean 2, sum of squares 20, s = sqrt(20 / 9).
  EXPECT_DOUBLE_EQ(m.lane_changes, 2.0);
  EXPECT_NEAR(m.lane_changes_half, kZ * std::sqrt(20.0 / 9) / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(m.lane_changes_half, 0.923936, 1e-6);
  // MPGe over the 8 episodes that have one: 100 110 120 130 140 150 160 170.
  EXPECT_DOUBLE_EQ(m.mpge, 135.0);
  const auto [mpge, mpge_half] = mean_half({100, 110, 120, 130, 140, 150, 160, 170});
  EXPECT_DOUBLE_EQ(mpge, 135.0);
  EXPECT_NEAR(m.mpge_half, mpge_half, 1e-9);
  // Without an ego collision (1 has no MPGe, 4 and 7 are left out): 100 110 120 140 160 170.
  const auto [clean, clean_half] = mean_half({100, 110, 120, 140, 160, 170});
  EXPECT_NEAR(m.mpge_clean, 800.0 / 6, 1e-9);
  EXPECT_NEAR(m.mpge_clean, clean, 1e-9);
  EXPECT_NEAR(m.mpge_clean_half, clean_half, 1e-9);
  std::vector<double> speeds;
  for (int k = 0; k < 10; ++k) speeds.push_back(f.a[static_cast<std::size_t>(k)].speed);
  const auto [v, v_half] = mean_half(speeds);
  EXPECT_NEAR(m.mean_speed_mps, 20.75, 1e-12);
  EXPECT_NEAR(m.mean_speed_mps, v, 1e-12);
  EXPECT_NEAR(m.mean_speed_half, v_half, 1e-9);
}

TEST(CellMetrics, NoCollisionGivesALowerBoundOfExactlyZero) {
  Fixture f;
  const auto cells = read_cell_metrics(f.db, f.campaign);
  ASSERT_EQ(cells.size(), 3u);
  const CellMetrics& m = cells[1];
  EXPECT_EQ(m.cars, 0);
  EXPECT_EQ(m.episodes, 10);
  EXPECT_EQ(m.ego_collisions, 0);
  EXPECT_EQ(m.collision_rate_pct, 0.0);
  EXPECT_EQ(m.collision_rate_lo_pct, 0.0);
  EXPECT_EQ(m.collision_rate_filtered_lo_pct, 0.0);
  // 0 of 10: the upper end is z^2 / (n + z^2).
  EXPECT_NEAR(m.collision_rate_hi_pct, 100 * kZ * kZ / (10 + kZ * kZ), 1e-9);
  EXPECT_NEAR(m.collision_rate_hi_pct, wilson_pct(0, 10).second, 1e-9);
  EXPECT_EQ(std::round(m.collision_rate_hi_pct * 100) / 100, 27.75);
  EXPECT_NEAR(m.collision_rate_filtered_hi_pct, m.collision_rate_hi_pct, 1e-12);
  // No collision: the clean MPGe is the MPGe.
  EXPECT_DOUBLE_EQ(m.mpge, 104.5);
  EXPECT_DOUBLE_EQ(m.mpge_clean, 104.5);
  EXPECT_DOUBLE_EQ(m.mpge_half, m.mpge_clean_half);
  // Every speed 25: no spread.
  EXPECT_DOUBLE_EQ(m.mean_speed_mps, 25.0);
  EXPECT_EQ(m.mean_speed_half, 0.0);
}

TEST(CellMetrics, OneEpisodeAllCollidedHasNoHalfWidthsAndAnUpperBoundOf100) {
  Fixture f;
  const auto cells = read_cell_metrics(f.db, f.campaign);
  ASSERT_EQ(cells.size(), 3u);
  const CellMetrics& m = cells[2];
  EXPECT_EQ(m.policy, "fsm");
  EXPECT_EQ(m.cars, 10);
  EXPECT_EQ(m.episodes_planned, 3);
  EXPECT_EQ(m.episodes, 1);
  EXPECT_EQ(m.ego_collisions, 1);
  EXPECT_EQ(m.ego_collisions_filtered, 0);  // outer lanes into the middle
  EXPECT_EQ(m.collision_rate_pct, 100.0);
  EXPECT_EQ(m.collision_rate_hi_pct, 100.0);
  EXPECT_NEAR(m.collision_rate_lo_pct, wilson_pct(1, 1).first, 1e-9);
  EXPECT_EQ(m.collision_rate_filtered_pct, 0.0);
  EXPECT_EQ(m.collision_rate_filtered_lo_pct, 0.0);
  EXPECT_DOUBLE_EQ(m.lane_changes, 3.0);
  EXPECT_TRUE(std::isnan(m.lane_changes_half));
  EXPECT_DOUBLE_EQ(m.mpge, 90.0);
  EXPECT_TRUE(std::isnan(m.mpge_half));
  // Its only episode collided: no clean MPGe.
  EXPECT_TRUE(std::isnan(m.mpge_clean));
  EXPECT_TRUE(std::isnan(m.mpge_clean_half));
  EXPECT_TRUE(std::isnan(m.mean_speed_half));
}

// Issue 34's example of a metric added through the metric table: the share of the ego collisions
// that are merges, with Wilson's interval over the ego collisions.
TEST(CellMetrics, MergeShareIsTheMergesAmongTheEgoCollisions) {
  Fixture f;
  // Of A's three ego collisions (1, 4, 7) two are merges; 10 is a merge beyond the plan.
  f.db.exec("UPDATE episodes SET collision_kind = 'merge' WHERE run_id = " +
            std::to_string(f.run_a) + " AND episode IN (4, 7, 10)");
  const auto cells = read_cell_metrics(f.db, f.campaign);
  ASSERT_EQ(cells.size(), 3u);
  const CellMetrics& a = cells[0];
  EXPECT_EQ(a.ego_merge_collisions, 2);
  EXPECT_DOUBLE_EQ(a.merge_share_pct, 200.0 / 3);
  const auto [lo, hi] = wilson_pct(2, 3);
  EXPECT_NEAR(a.merge_share_lo_pct, lo, 1e-9);
  EXPECT_NEAR(a.merge_share_hi_pct, hi, 1e-9);
  // No ego collision: no share.
  const CellMetrics& b = cells[1];
  EXPECT_EQ(b.ego_merge_collisions, 0);
  EXPECT_TRUE(std::isnan(b.merge_share_pct));
  EXPECT_TRUE(std::isnan(b.merge_share_lo_pct));
  EXPECT_TRUE(std::isnan(b.merge_share_hi_pct));
  // One rear-end collision: 0 % with a lower end of exactly 0.
  const CellMetrics& c = cells[2];
  EXPECT_EQ(c.ego_merge_collisions, 0);
  EXPECT_EQ(c.merge_share_pct, 0.0);
  EXPECT_EQ(c.merge_share_lo_pct, 0.0);
  EXPECT_NEAR(c.merge_share_hi_pct, wilson_pct(0, 1).second, 1e-9);
}

TEST(CellMetrics, RowsComeInCampaignOrderAndOnlyCellsWithEpisodes) {
  Fixture f;
  const auto cells = read_cell_metrics(f.db, f.campaign);
  ASSERT_EQ(cells.size(), 3u);  // position 3 has no episodes
  EXPECT_EQ(cells[0].policy + " " + std::to_string(cells[0].cars), "av 10");
  EXPECT_EQ(cells[1].policy + " " + std::to_string(cells[1].cars), "av 0");
  EXPECT_EQ(cells[2].policy + " " + std::to_string(cells[2].cars), "fsm 10");
  // The view itself lists the same three cells.
  SqliteStatement q(f.db,
                    "SELECT group_concat(position, ',') FROM (SELECT position FROM cell_metrics "
                    "WHERE campaign_id = ?1 ORDER BY position)");
  q.bind(1, f.campaign);
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_text(0), "0,1,2");
  EXPECT_TRUE(read_cell_metrics(f.db, f.campaign + 1).empty());
}

TEST(CellMetrics, EachCampaignCountsItsOwnEpisodesOfASharedRun) {
  Fixture f;
  // A second campaign whose only cell is run A with 5 episodes: 1 and 4 collided, 4 filtered.
  const std::int64_t other = insert_campaign(f.db, "key 2");
  insert_cell(f.db, other, 0, "same", "mix", 10, f.run_a, 5);
  const auto cells = read_cell_metrics(f.db, other);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].policy, "same");
  EXPECT_EQ(cells[0].episodes, 5);
  EXPECT_EQ(cells[0].ego_collisions, 2);
  EXPECT_EQ(cells[0].ego_collisions_filtered, 1);
  EXPECT_DOUBLE_EQ(cells[0].collision_rate_pct, 40.0);
  EXPECT_DOUBLE_EQ(cells[0].lane_changes, 2.0);  // 0 1 2 3 4
  EXPECT_DOUBLE_EQ(cells[0].mpge, 115.0);        // 100 110 120 130
  EXPECT_DOUBLE_EQ(cells[0].mpge_clean, 110.0);  // 100 110 120
  // The first campaign is unchanged.
  EXPECT_EQ(read_cell_metrics(f.db, f.campaign)[0].episodes, 10);
  EXPECT_EQ(campaign_episodes_stored(f.db, other), 5);
  // 10 of A (not 12), 10 of B, 1 of C, none of D.
  EXPECT_EQ(campaign_episodes_stored(f.db, f.campaign), 21);
}

TEST(CampaignRecords, OpenCampaignFindsItsKeyAndRecordsTheLastRun) {
  test::TempDir dir;
  SqliteDb db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  CampaignRow row;
  row.name = "quick";
  row.campaign_key = "seed 1\n";
  row.file = "q.yaml";
  row.file_text = "seed: 1\n";
  row.command_line = "ecosim eval q.yaml";
  row.episodes_per_cell = 4;
  row.started_at = "2026-01-01T00:00:00.000Z";
  const std::int64_t id = open_campaign(db, row);
  CampaignRow again = row;
  again.command_line = "ecosim eval q.yaml --episodes-per-cell 8";
  again.episodes_per_cell = 8;
  again.started_at = "2027-01-01T00:00:00.000Z";
  EXPECT_EQ(open_campaign(db, again), id);
  CampaignRow other = row;
  other.campaign_key = "seed 2\n";
  EXPECT_NE(open_campaign(db, other), id);
  SqliteStatement q(db,
                    "SELECT command_line, episodes_per_cell, started_at, finished_at IS NULL "
                    "FROM campaigns WHERE campaign_id = ?1");
  q.bind(1, id);
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_text(0), "ecosim eval q.yaml --episodes-per-cell 8");
  EXPECT_EQ(q.column_int(1), 8);
  EXPECT_EQ(q.column_text(2), "2026-01-01T00:00:00.000Z");  // when it first started
  EXPECT_EQ(q.column_int(3), 1);
  q.reset();
  const auto finished_at = [&] {
    SqliteStatement f(db,
                      "SELECT coalesce(finished_at, 'NULL') FROM campaigns WHERE "
                      "campaign_id = ?1");
    f.bind(1, id);
    return f.step() ? f.column_text(0) : "no row";
  };
  set_campaign_finished(db, id, std::string("2026-01-02T00:00:00.000Z"));
  EXPECT_EQ(finished_at(), "2026-01-02T00:00:00.000Z");
  set_campaign_finished(db, id, std::nullopt);
  EXPECT_EQ(finished_at(), "NULL");

  // Re-recording a cell points it at another run and count.
  const std::int64_t r1 = insert_run(db, "r1"), r2 = insert_run(db, "r2");
  record_campaign_cell(db, id, 0, "av", "mix", 10, r1, 4);
  record_campaign_cell(db, id, 0, "av", "mix", 10, r2, 8);
  SqliteStatement c(db, "SELECT count(*), max(run_id), max(episodes) FROM campaign_cells");
  ASSERT_TRUE(c.step());
  EXPECT_EQ(c.column_int(0), 1);
  EXPECT_EQ(c.column_int(1), r2);
  EXPECT_EQ(c.column_int(2), 8);
}

// Issue 21: the run_rewards view, per run the ego's reward per step sum(R) / sum(T) with the
// delta-method half-width of the ratio estimator, on four episodes worked out by hand:
// (R, T) = (-30, 10), (-50, 20), (-20, 10), (-100, 40): r = -200 / 80 = -2.5, the residuals
// R - r T are -5, 0, 5, 0, so var = (25 + 25) / (n - 1) / (n mean(T)^2) with n = 4, mean(T) = 20.
// A database whose view was dropped gets it back; a run of one episode has no half-width.
TEST(RunRewards, RewardPerStepWithTheDeltaMethodInterval) {
  test::TempDir dir;
  SqliteDb db = SqliteDb::open_for_writing(dir.path() / "r.db");
  ensure_results_schema(db);
  db.exec("DROP VIEW run_rewards");
  ensure_results_schema(db);
  const std::int64_t run = insert_run(db, "a"), single = insert_run(db, "b");
  const double reward[] = {-30, -50, -20, -100};
  const int steps[] = {10, 20, 10, 40};
  for (int k = 0; k < 4; ++k) {
    insert_episode(db, run, {k, k == 2, 0, 100, 20.0});
    db.exec("UPDATE episodes SET reward_r = " + sql_number(reward[k]) +
            ", steps = " + std::to_string(steps[k]) + " WHERE run_id = " + std::to_string(run) +
            " AND episode = " + std::to_string(k));
  }
  insert_episode(db, single, {0, false, 0, 100, 20.0});
  SqliteStatement q(db,
                    "SELECT policy, episodes, steps, reward_total, reward_per_step, "
                    "reward_per_step_half, ego_collisions, collision_rate_pct, "
                    "reward_per_step_half IS NULL, collision_rate_lo_pct, collision_rate_hi_pct "
                    "FROM run_rewards ORDER BY run_id");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_text(0), "random");
  EXPECT_EQ(q.column_int(1), 4);
  EXPECT_EQ(q.column_int(2), 80);
  EXPECT_DOUBLE_EQ(q.column_double(3), -200);
  EXPECT_DOUBLE_EQ(q.column_double(4), -2.5);
  EXPECT_NEAR(q.column_double(5), kZ * std::sqrt(50.0 / 3 / (4 * 20.0 * 20.0)), 1e-12);
  EXPECT_EQ(q.column_int(6), 1);
  EXPECT_DOUBLE_EQ(q.column_double(7), 25);
  // Wilson's interval of 1 collision in 4 episodes, by hand.
  const double n = 4, p = 0.25, zz = kZ * kZ;
  const double centre = (p + zz / (2 * n)) / (1 + zz / n);
  const double half = kZ * std::sqrt(p * (1 - p) / n + zz / (4 * n * n)) / (1 + zz / n);
  EXPECT_NEAR(q.column_double(9), 100 * (centre - half), 1e-9);
  EXPECT_NEAR(q.column_double(10), 100 * (centre + half), 1e-9);
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int(1), 1);
  EXPECT_EQ(q.column_int(8), 1);
  EXPECT_FALSE(q.step());
}

}  // namespace
}  // namespace ecosim
