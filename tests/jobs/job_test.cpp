// The jobs layer on its own (issue 34): the one job's claims, shards and finish; the worker pool's
// split; how items become calls of an EpisodeWork.
#include "jobs/job.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <stdexcept>

#include "jobs/episode_work.hpp"
#include "jobs/worker_pool.hpp"
#include "results/sqlite_db.hpp"
#include "support/temp_dir.hpp"
#include "traffic/fake_traffic.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

RunRecord record(const std::string& key) {
  RunRecord r;
  r.kind = RunKind::Run;
  r.run_key = key;
  r.command_line = "ecosim run (test)";
  r.config_text = "seed: 1\n";
  r.started_at = "2026-01-01T00:00:00.000Z";
  return r;
}

JobRequest request(const std::filesystem::path& out, int episodes) {
  JobRequest r;
  r.out = out;
  r.runs = {record("job-test")};
  r.episodes = episodes;
  return r;
}

// The work is never run in these tests: the job's bookkeeping is what they check.
WorkFactory no_work() {
  return [](const TrafficFactory&) { return EpisodeWork{}; };
}

TEST(Job, ASecondJobOfTheSameRunIsRefusedUntilTheFirstEnds) {
  test::TempDir dir;
  const auto out = dir.path() / "r.db";
  {
    Job first(request(out, 3), no_work());
    EXPECT_EQ(first.todo().size(), 3u);
    try {
      Job second(request(out, 3), no_work());
      FAIL() << "a second job of the same run was not refused";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("is being written by another ecosim process"));
    }
  }
  Job again(request(out, 3), no_work());  // the claim ended with the first job
  EXPECT_TRUE(again.resumed());
  EXPECT_EQ(again.run_ids(), std::vector<std::int64_t>{1});
}

TEST(Job, ListsOnlyTheEpisodesOfItsShard) {
  test::TempDir dir;
  JobRequest r = request(dir.path() / "r.db", 7);
  r.shard = {1, 3};
  Job job(r, no_work());
  EXPECT_EQ(job.todo(), (EpisodeItems{{0, 1}, {0, 4}}));
}

TEST(Job, ACountedJobFinishesItsRunOnceEveryEpisodeIsCounted) {
  test::TempDir dir;
  const auto out = dir.path() / "r.db";
  JobRequest r = request(out, 5);
  r.counted_from = 5;  // a training whose checkpoint holds all five
  Job job(r, no_work());
  EXPECT_TRUE(job.todo().empty());
  EXPECT_EQ(job.finish(), 5);
  SqliteStatement q(job.db(), "SELECT finished_at IS NOT NULL FROM runs WHERE run_id = ?1");
  q.bind(1, job.run_ids().front());
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int(0), 1);
}

TEST(Job, AnUncountedJobWithEpisodesMissingLeavesItsRunUnfinished) {
  test::TempDir dir;
  Job job(request(dir.path() / "r.db", 2), no_work());
  EXPECT_EQ(job.finish(), 0);  // nothing stored yet
  SqliteStatement q(job.db(), "SELECT finished_at IS NULL FROM runs");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int(0), 1);
}

TEST(WorkerPool, EachWorkerRunsTheItemsOfItsResidueInItsOwnProcess) {
  test::TempDir dir;
  const std::vector<int> todo = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  int last = -1;
  const bool ok = run_in_workers(
      3, todo,
      [&](const std::vector<int>& share, const std::function<void(int)>& report) {
        std::ofstream f(dir.path() / ("share-" + std::to_string(share.front())));
        for (std::size_t k = 0; k < share.size(); ++k) {
          f << share[k] << ' ';
          report(static_cast<int>(k) + 1);
        }
      },
      [&](int done) { last = done; });
  EXPECT_TRUE(ok);
  EXPECT_EQ(last, 10);  // the parent's last report is the sum of the workers'
  const auto read = [&](int first) {
    std::ifstream f(dir.path() / ("share-" + std::to_string(first)));
    std::vector<int> v;
    for (int x; f >> x;) v.push_back(x);
    return v;
  };
  EXPECT_EQ(read(0), (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(read(1), (std::vector<int>{1, 4, 7}));
  EXPECT_EQ(read(2), (std::vector<int>{2, 5, 8}));
}

TEST(WorkerPool, AWorkerThatFailsMakesThePoolReportFailure) {
  const bool ok = run_in_workers(
      2, {0, 1, 2, 3},
      [](const std::vector<int>& share, const std::function<void(int)>&) {
        if (share.front() == 1) throw std::runtime_error("worker test failure");
      },
      nullptr);
  EXPECT_FALSE(ok);
}

class NoSinks final : public GroupSinks {
 public:
  EpisodeSink& of_group(int, const Plan&) override { throw Error("not used"); }
};

TEST(EpisodeWork, ConsecutiveItemsOfAGroupAreOneCallAndAStopEndsBeforeTheNext) {
  std::vector<std::pair<int, std::vector<int>>> calls;
  std::atomic<bool> stop{false};
  EpisodeWork w;
  w.run = [&](Traffic&, int group, const std::vector<int>& episodes, GroupSinks&,
              const std::atomic<bool>*) {
    calls.emplace_back(group, episodes);
    if (calls.size() == 2) stop = true;
  };
  RingRoad road;
  road.lanes = 3;
  road.circumference_m = 500;
  road.edges = {"ring"};
  road.edge_offset_m = {0};
  road.edge_length_m = {500};
  FakeTraffic traffic(road, 5.0);
  NoSinks sinks;
  run_episode_items(w, traffic, {{0, 0}, {0, 1}, {1, 0}, {0, 2}}, sinks, &stop);
  const std::vector<std::pair<int, std::vector<int>>> expected = {{0, {0, 1}}, {1, {0}}};
  EXPECT_EQ(calls, expected);
}

}  // namespace
}  // namespace ecosim
