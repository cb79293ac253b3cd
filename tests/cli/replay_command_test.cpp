// Replay of stored episodes through libtraci: headless accuracy, errors, and (under Xvfb) a
// screenshot from sumo-gui.
#include <png.h>

#include <cstdlib>
#include <fstream>

#include "replay/traci_replay.hpp"
#include "support/cli_runner.hpp"
#include "support/db_dump.hpp"
#include "support/error_matchers.hpp"
#include "support/scenario_builder.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

// A run of `episodes` short episodes on a copy of the shipped scenario in directory `d`.
std::filesystem::path make_run_in(const std::filesystem::path& d, const std::string& ego,
                                  int episodes = 2, const std::string& record = "all") {
  const auto src = test::shipped_scenario().parent_path();
  std::filesystem::create_directories(d);
  for (const char* f :
       {"scenario.sumocfg", "ring.net.xml", "vehicles.rou.xml", "replay-view.xml"}) {
    std::filesystem::copy_file(src / f, d / f, std::filesystem::copy_options::overwrite_existing);
  }
  std::string exp = read_text_file(test::level0_experiment());
  exp.replace(exp.find("../../data"), 10, (src.parent_path().parent_path() / "data").string());
  std::ofstream(d / "experiment.yaml") << exp;
  const auto db = d / "r.db";
  EXPECT_EQ(test::run_ecosim({"run", (d / "scenario.sumocfg").string(), "--episodes",
                              std::to_string(episodes), "--episode-steps", "60", "--ego-policy",
                              ego, "--record", record, "--out", db.string(), "--quiet"})
                .code,
            0);
  return db;
}

std::filesystem::path make_run(const test::TempDir& dir, const std::string& ego, int episodes = 2,
                               const std::string& record = "all") {
  return make_run_in(dir.path(), ego, episodes, record);
}

TEST(Replay, HeadlessReplayPutsEveryVehicleWithinOneCentimetreAndInItsLane) {
  test::TempDir dir;
  // A random ego collides and changes lanes, so removals and lane changes are replayed too; a
  // change of 2 s puts the car on a lane line for a step, which its stored x, y hold.
  const auto db = make_run(dir, "random", 3);
  EXPECT_GT(test::count_rows(db, "SELECT sum(lane_changes_total) FROM episodes"), 3);
  for (int episode = 0; episode < 3; ++episode) {
    const StoredEpisode e = load_stored_episode(db, 0, episode);
    ReplayOptions o;
    o.headless = true;
    o.verify = true;
    const ReplayReport r = replay_episode(e, o);
    EXPECT_EQ(r.steps, e.steps);
    EXPECT_LT(r.max_position_error_m, 0.01) << "episode " << episode;
    EXPECT_EQ(r.lane_mismatches, 0) << "episode " << episode;
  }
}

TEST(Replay, BeginAndEndSelectTheSteps) {
  test::TempDir dir;
  const auto db = make_run(dir, "level0", 1);
  ReplayOptions o;
  o.headless = o.verify = true;
  o.begin_s = 20;
  o.end_s = 35;
  const ReplayReport r = replay_episode(load_stored_episode(db, 0, 0), o);
  EXPECT_EQ(r.steps, 15);
  EXPECT_LT(r.max_position_error_m, 0.01);
}

// Any path `run` accepts, replay accepts: SUMO 1.15's libtraci start split the scenario's path
// at the space (issue 12).
TEST(Replay, AScenarioPathWithASpaceReplays) {
  test::TempDir dir;
  const auto db = make_run_in(dir.path() / "a space", "level0", 1);
  ReplayOptions o;
  o.headless = o.verify = true;
  const ReplayReport r = replay_episode(load_stored_episode(db, 0, 0), o);
  EXPECT_EQ(r.steps, 60);
  EXPECT_LT(r.max_position_error_m, 0.01);
}

// A window outside the episode is an error, not a replay of nothing that exits 0.
TEST(Replay, ABeginAfterTheEpisodesEndIsRefused) {
  test::TempDir dir;
  const auto db = make_run(dir, "level0", 1);
  const test::CliResult r =
      test::run_ecosim({"replay", db.string(), "--episode", "0", "--headless", "--begin", "500"});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--begin 500: expected 0 <= begin <= end <= 60"));
}

TEST(Replay, EpisodeWithoutStepsIsRefused) {
  test::TempDir dir;
  const auto db = make_run(dir, "level0", 1, "none");
  EXPECT_THROW_MSG(load_stored_episode(db, 0, 0), InputError,
                   HasSubstr("episode 0 of run 1 was recorded without steps"));
  EXPECT_THROW_MSG(load_stored_episode(db, 0, 7), InputError, HasSubstr("no episode 7 in any run"));
}

TEST(Replay, MissingOrChangedScenarioFilesAreRefused) {
  test::TempDir dir;
  const auto db = make_run(dir, "level0", 1);
  std::string net = read_text_file(dir.path() / "ring.net.xml");
  dir.write("ring.net.xml", net + "<!-- edited -->\n");
  EXPECT_THROW_MSG(load_stored_episode(db, 0, 0), InputError,
                   HasSubstr("ring.net.xml differs from the one run 1 used (CRC-32"));
  std::filesystem::remove(dir.path() / "ring.net.xml");
  EXPECT_THROW_MSG(load_stored_episode(db, 0, 0), InputError,
                   HasSubstr("ring.net.xml, which is missing"));
  const auto r = test::run_ecosim({"replay", db.string(), "--episode", "0", "--headless"});
  EXPECT_EQ(r.code, 2);
}

// Issue 19 D: an eval campaign's episodes recorded with --record all replay too (each cell is a
// run of kind 'eval'); replay used to answer "no episode 0 in run 1".
TEST(Replay, AnEvalCampaignsRecordedEpisodeReplays) {
  test::TempDir dir;
  const auto campaign =
      dir.write("c.yaml", "name: tiny\nscenario: " + test::shipped_scenario().string() +
                              "\nexperiment: " + test::level0_experiment().string() +
                              "\nseed: 3\nepisodes_per_cell: 1\nepisode_steps: 20\n"
                              "cars: [8]\npolicies: {r: random}\n"
                              "environments: {l0: {mix: {level0: 1, level1: 0, "
                              "level2: 0}}}\ncells:\n  - {policies: [r], "
                              "environments: [l0]}\nrecord: {steps: all, out: " +
                              (dir.path() / "e.db").string() + "}\n");
  const auto db = dir.path() / "e.db";
  ASSERT_EQ(test::run_ecosim({"eval", campaign.string(), "--quiet"}).code, 0);
  ASSERT_EQ(test::count_rows(db, "SELECT count(*) FROM runs WHERE kind = 'eval'"), 1);
  const StoredEpisode e = load_stored_episode(db, 0, 0);
  ReplayOptions o;
  o.headless = true;
  o.verify = true;
  const ReplayReport r = replay_episode(e, o);
  EXPECT_EQ(r.steps, e.steps);
  EXPECT_LT(r.max_position_error_m, 0.01);
  EXPECT_EQ(r.lane_mismatches, 0);
  const auto cli = test::run_ecosim({"replay", db.string(), "--episode", "0", "--run", "1",
                                     "--headless", "--verify", "--delay", "0"});
  EXPECT_EQ(cli.code, 0) << cli.err;
}

TEST(Replay, EpisodesCommandListsAndFilters) {
  test::TempDir dir;
  const auto db = make_run(dir, "random", 3);
  auto r = test::run_ecosim({"episodes", db.string()});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("3 of 3 matching episodes shown"));
  const long long collided =
      test::count_rows(db, "SELECT count(*) FROM episodes WHERE collision_step IS NOT NULL");
  r = test::run_ecosim({"episodes", db.string(), "--collisions"});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr(std::to_string(collided) + " of " + std::to_string(collided) +
                               " matching episodes shown"));
  r = test::run_ecosim({"episodes", db.string(), "--limit", "1"});
  EXPECT_THAT(r.out, HasSubstr("1 of 3 matching episodes shown (--limit for more)"));
}

// Reads a PNG into RGB triples (libpng's simplified API).
std::vector<unsigned char> read_png(const std::filesystem::path& path, int& w, int& h) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return {};
  img.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> px(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, px.data(), 0, nullptr)) return {};
  w = static_cast<int>(img.width);
  h = static_cast<int>(img.height);
  return px;
}

// Runs under Xvfb (CTest entry replay_gui_under_xvfb); skipped where no display exists.
TEST(ReplayGui, ScreenshotIsNotBlankAndShowsTheEgo) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run through xvfb-run";
  test::TempDir dir;
  const auto db = make_run(dir, "level0", 1);
  const auto shots = dir.path() / "shots";
  const auto r = test::run_ecosim({"replay", db.string(), "--episode", "0", "--screenshots",
                                   shots.string(), "--every", "20", "--delay", "0", "--end", "40"});
  ASSERT_EQ(r.code, 0) << r.err;
  int w = 0, h = 0;
  const auto px = read_png(shots / "step_0040.png", w, h);
  ASSERT_FALSE(px.empty()) << "no readable screenshot";
  ASSERT_GT(w, 100);
  std::size_t ego = 0, distinct_first = 0;
  for (std::size_t i = 0; i + 2 < px.size(); i += 3) {
    const int R = px[i], G = px[i + 1], B = px[i + 2];
    if (R > 180 && G < 60 && B < 60) ++ego;  // the ego's red
    if (R != px[0] || G != px[1] || B != px[2]) ++distinct_first;
  }
  EXPECT_GT(distinct_first, px.size() / 3 / 20) << "the screenshot is (nearly) one colour";
  EXPECT_GT(ego, 50u) << "no ego-red pixels";
}

}  // namespace
}  // namespace ecosim
