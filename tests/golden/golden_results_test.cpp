// Golden results: a small fixed `ecosim run` (random and constant-action drivers, so that lane
// changes and collisions occur; every step recorded), the same scenario with the FSM ego, a short
// `ecosim train`, and a run of the policy it trained. The tables (minus run ids, timestamps,
// versions, command lines and the paths of this checkout and of the temp dir) and the trained
// policy hash to the values below.
//
// A refactoring must leave these hashes unchanged. A change that alters results on purpose
// updates them in the same commit and says why in its message; the failure prints the new values.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "policy/policy_file.hpp"
#include "results/sqlite_db.hpp"
#include "support/cli_runner.hpp"
#include "support/db_dump.hpp"
#include "support/scenario_builder.hpp"
#include "support/schema_drops.hpp"
#include "support/temp_dir.hpp"
#include "util/data_dir.hpp"

namespace ecosim {
namespace {

// Stored hashes (FNV-1a, 64 bits) of the golden outputs.
// Every hash changed on purpose with issue 18, part 1: a drawn action that is not allowed is
// carried out as maintain instead of a draw renormalised over the allowed actions, so the random
// and trained drivers act differently; run 1 has 6 episodes instead of 4, because under the rule
// its level-0 ego collided only once in 4 and the fixture must hold several ego collisions.
// And again with part 2: lane changes take 2 s (kinematics.lane_change_s), a car mid-change is
// seen in both lanes, and collisions use lateral positions; the runs hash holds the new key.
// And with part 3: the shipped ring's circumference is 1800 m (calibrated, docs/world.md; since
// issue 30, tests/data/highway3-1800).
// Episodes again with results schema 5: the new column kinetic_energy_change_j; nothing else moved.
// And with schema 6 (issue 20): the new column ego_addon_aborts (0 here: no add-on); the steps,
// runs, training and policy hashes did not move, so runs without the add-on are as before.
constexpr const char* kGoldenEpisodes = "ecbc782ff3b7c8dd";
constexpr const char* kGoldenSteps = "ac0a3059b3b41444";
constexpr const char* kGoldenRuns = "a3df2a1a68c58ac5";
constexpr const char* kGoldenTraining = "d334ce3dbfe6dbbd";
constexpr const char* kGoldenPolicy = "3bf877840e85d62b";
// Issue 30: the traction limit (kinematics.powertrain_limit, default all) changes what every
// vehicle reaches, so every output of the default world is new. The hashes above are kept, as
// those of the world before it: the same commands with powertrain_limit none, hashed without
// results schema 8's new columns, must give them bit for bit (runs of that world keep their
// identity and their episodes). Steps again with results schema 9 (issue 32): the anatomy's
// columns of the ego's collisions; nothing else moved. Episodes and steps again with issue 32's
// FSM reading: with the traction limit, ecosim no longer clamps the FSM's acceleration to +-5 m/s^2
// (the vehicle bounds it), so the fixture's FSM episodes move; the runs, training and policy hashes
// did not, and the world without the limit keeps the clamp and its hashes above. Every hash again
// with issue 30's one adjustment of the calibrated ring, 1800 -> 2100 m (docs/world.md): the world
// before issue 30 keeps its hashes on a copy of the 1800-m ring (tests/data/highway3-1800).
constexpr const char* kLimitedEpisodes = "21e0e44cf4f51a14";
constexpr const char* kLimitedSteps = "4f4d6ef47efaac7c";
constexpr const char* kLimitedRuns = "b3cd2ec38bbf887b";
constexpr const char* kLimitedTraining = "369dc42033bea682";
constexpr const char* kLimitedPolicy = "eacc8ce1c779061d";

// Results schema 8's and 9's columns, dropped to hash the world without the limit as before.
const std::string kDropSchema8Columns = test::kDropSchema9 + test::kDropSchema8;

struct Hashes {
  std::string episodes, steps, runs, training, policy;
};

std::string fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[20];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// Every occurrence of `from` in `s` replaced by `to`.
std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) {
    s.replace(p, from.size(), to);
  }
  return s;
}

class GoldenResults : public ::testing::Test {
 protected:
  // Paths that differ between checkouts and temp dirs become placeholders.
  std::string normalise(const std::string& s) const {
    // The old world's copy of the ring reads as the shipped scenario it was
    // (tests/data/highway3-1800).
    const std::string shipped = replace_all(s, scenario_.parent_path().string(),
                                            test::shipped_scenario().parent_path().string());
    return replace_all(replace_all(shipped, dir_.path().string(), "<tmp>"), source_root().string(),
                       "<src>");
  }
  static std::filesystem::path source_root() {
    return test::shipped_scenario().parent_path().parent_path().parent_path();
  }
  std::string experiment_head(int seed, int episodes, int steps) const {
    return "scenario: " + scenario_.string() + "\nseed: " + std::to_string(seed) +
           "\nepisodes: " + std::to_string(episodes) + "\nepisode_steps: " + std::to_string(steps) +
           "\nego: {vehicle: " + (data_dir() / "vehicles/leaf40/vehicle.yaml").string() + "}\n";
  }
  // The runs' rows that must not change: kind, seed, the resolved configuration and the identity
  // (a rerun finds its run and checkpoint by it), but for runs with a policy file as input, whose
  // identity holds the file's CRC-32, which depends on the revision that built the trainer.
  std::string runs_text(const std::filesystem::path& db) const {
    SqliteDb con = SqliteDb::open_read_only(db);
    SqliteStatement q(con,
                      "SELECT kind, seed, config_text, CASE WHEN run_id IN (SELECT run_id FROM "
                      "run_files WHERE role LIKE 'policy:%') THEN '-' ELSE run_key END "
                      "FROM runs ORDER BY run_id");
    std::string out;
    while (q.step()) {
      out += q.column_text(0) + "|" + q.column_text(1) + "|" + normalise(q.column_text(2)) + "|" +
             normalise(q.column_text(3)) + "\n";
    }
    SqliteStatement f(con, "SELECT run_id, role, path FROM run_files ORDER BY run_id, role");
    while (f.step()) {
      out += f.column_text(0) + "|" + f.column_text(1) + "|" + normalise(f.column_text(2)) + "\n";
    }
    return out;
  }
  // The policy file's contents but the build's revision; the configuration with paths normalised.
  std::string policy_text(const std::filesystem::path& file) const {
    const PolicyFileContents c = read_policy_file(file);
    const auto& h = c.header;
    std::string out = std::to_string(h.format_version) + "|" + std::to_string(h.observations) +
                      "|" + std::to_string(h.actions) + "|" + std::to_string(h.min_visits) + "|" +
                      std::to_string(h.seed) + "|" + std::to_string(h.episodes) + "|" + h.name +
                      "|" + normalise(h.training_config) + "\n";
    for (const auto& s : c.states) {
      out += std::to_string(s.observation) + "|" + std::to_string(s.visits) + "|";
      char bits[sizeof s.pi];
      std::memcpy(bits, s.pi.data(), sizeof bits);
      out.append(bits, sizeof bits);
      out += "\n";
    }
    return out;
  }

  // The fixture's commands with `extra` arguments (--set ...) into `name`.db, hashed; `before`:
  // drop results schema 8's columns first.
  Hashes run_fixture(const std::string& name, const std::vector<std::string>& extra, bool before) {
    const auto db = dir_.path() / (name + ".db");
    // Run 1: level-0 ego (the default), level-1 cars random, level-2 cars always moving left: lane
    // changes and collisions of every kind of driver. (This configuration once had a second `ego:`
    // map with `policy: random`, which YAML read silently as the first; duplicate keys are errors
    // now, and the line that never took effect is gone: the stored hashes are those of what ran.)
    const auto run_cfg = dir_.write(
        name + ".yaml",
        experiment_head(5, 6, 60) +
            "traffic: {cars: [24, 30], mix: {level0: 0.3, level1: 0.4, level2: 0.3}, policies: "
            "{level0: level0, level1: random, level2: 'constant:move_left'}}\n"
            "record: {steps: all, out: " +
            name + ".db}\n");
    const std::string scenario = scenario_.string();
    const auto with = [&](std::vector<std::string> args) {
      args.insert(args.end(), extra.begin(), extra.end());
      return test::run_ecosim(args).code;
    };
    EXPECT_EQ(with({"run", scenario, "--config", run_cfg.string(), "--quiet"}), 0);
    // Run 2: the FSM ego in the same traffic, on 2 workers.
    EXPECT_EQ(with({"run", scenario, "--config", run_cfg.string(), "--ego-policy", "fsm",
                    "--workers", "2", "--quiet"}),
              0);
    // A short training against level-0 and random cars.
    const auto train_cfg = dir_.write(
        name + ".train.yaml",
        experiment_head(9, 30, 50) +
            "traffic: {cars: [10, 20], mix: {level0: 0.5, level1: 0.5, level2: 0}, policies: "
            "{level1: random}}\nreward: {w5: 0}\nrecord: {steps: none, out: " +
            name +
            ".db}\n"
            "training: {name: golden, observations: 13, min_visits: 2, block_episodes: 10, "
            "checkpoint_episodes: 10, policy: " +
            name + ".policy}\n");
    EXPECT_EQ(with({"train", train_cfg.string(), "--quiet"}), 0);
    // Run 3: the trained policy as the ego.
    const auto policy = dir_.path() / (name + ".policy");
    EXPECT_EQ(with({"run", scenario, "--config", run_cfg.string(), "--ego-policy", policy.string(),
                    "--episodes", "2", "--quiet"}),
              0);

    // Every command names the simulator in its run row (run, train: given to the plan by the
    // command).
    EXPECT_EQ(
        test::count_rows(db, "SELECT count(*) FROM runs WHERE sumo_version LIKE 'SUMO 1.15%'"),
        test::count_rows(db, "SELECT count(*) FROM runs"));
    EXPECT_EQ(test::count_rows(db, "SELECT count(*) FROM runs WHERE kind = 'train'"), 1);
    // The fixture covers what it must: lane changes, ego and other collisions, FSM modes.
    EXPECT_GT(test::count_rows(db, "SELECT sum(lane_changes_total) FROM episodes"), 20);
    EXPECT_GT(
        test::count_rows(db, "SELECT count(*) FROM episodes WHERE collision_step IS NOT NULL"), 1);
    EXPECT_GT(test::count_rows(db, "SELECT count(*) FROM collisions WHERE vehicle_a > 0"), 0);
    EXPECT_GT(test::count_rows(db, "SELECT sum(fsm_steps_a + fsm_steps_c) FROM episodes"), 0);
    EXPECT_EQ(test::count_rows(db, "SELECT count(*) FROM training_blocks"), 3);

    if (const char* keep = std::getenv("ECOSIM_GOLDEN_KEEP")) {  // to see what changed
      std::filesystem::copy_file(db, std::string(keep) + (before ? ".before" : ""),
                                 std::filesystem::copy_options::overwrite_existing);
    }
    if (before) SqliteDb::open_for_writing(db).exec(kDropSchema8Columns);
    const std::string episodes =
        fnv1a(normalise(test::dump_table(db, "episodes", "run_id, episode")));
    const std::string steps =
        fnv1a(test::dump_table(db, "vehicle_steps", "run_id, episode, step, vehicle") +
              test::dump_table(db, "ego_steps", "run_id, episode, step") +
              test::dump_table(db, "collisions", "run_id, episode, step, vehicle_a, vehicle_b"));
    const std::string runs = fnv1a(runs_text(db));
    const std::string training = fnv1a(test::dump_table(db, "training_blocks", "run_id, block"));
    const std::string trained = fnv1a(policy_text(policy));
    std::printf("golden hashes (%s): episodes %s steps %s runs %s training %s policy %s\n",
                before ? "powertrain_limit none" : "default", episodes.c_str(), steps.c_str(),
                runs.c_str(), training.c_str(), trained.c_str());
    return {episodes, steps, runs, training, trained};
  }

  test::TempDir dir_;
  std::filesystem::path scenario_ = test::shipped_scenario();
};

TEST_F(GoldenResults, RunTrainAndTrainedPolicyHashToTheStoredValues) {
  const Hashes h = run_fixture("golden", {}, false);
  EXPECT_EQ(h.episodes, kLimitedEpisodes);
  EXPECT_EQ(h.steps, kLimitedSteps);
  EXPECT_EQ(h.runs, kLimitedRuns);
  EXPECT_EQ(h.training, kLimitedTraining);
  EXPECT_EQ(h.policy, kLimitedPolicy);
}

TEST_F(GoldenResults, WithoutTheTractionLimitTheWorldBeforeIssue30IsUnchanged) {
  const std::vector<std::string> none = {"--set", "kinematics.powertrain_limit=none"};
  // That world's ring: 1800 m (issue 30 adjusted the shipped one to 2100 m).
  scenario_ = source_root() / "tests/data/highway3-1800/scenario.sumocfg";
  const Hashes h = run_fixture("golden", none, true);  // the same names: they are hashed
  EXPECT_EQ(h.episodes, kGoldenEpisodes);
  EXPECT_EQ(h.steps, kGoldenSteps);
  EXPECT_EQ(h.runs, kGoldenRuns);
  EXPECT_EQ(h.training, kGoldenTraining);
  EXPECT_EQ(h.policy, kGoldenPolicy);
}

}  // namespace
}  // namespace ecosim
