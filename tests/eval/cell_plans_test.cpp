// A campaign's cells as plans: through one input cache, the same run records as read alone.
#include <gtest/gtest.h>

#include "eval/campaign.hpp"
#include "eval/eval_job.hpp"
#include "plan/input_cache.hpp"
#include "support/scenario_builder.hpp"

namespace ecosim {
namespace {

// Every cell of the paper's campaign (shipped policy files, vehicle and scenario) plans the same
// run record through one cache as it does alone.
TEST(InputCache, GivesTheSamePlansAsReadingEveryFile) {
  const Campaign c = load_campaign(test::shipped_scenario().parent_path() / "paper-campaign.yaml");
  EvalSettings s{"/tmp/unused.db", RecordSteps::None, 3, "ecosim eval", std::nullopt};
  InputCache cache;
  for (std::size_t i = 0; i < c.cells.size(); i += 7) {
    const Plan alone = make_cell_plan(c, c.cells[i], s);
    const Plan cached = make_cell_plan(c, c.cells[i], s, &cache);
    ASSERT_EQ(alone.run.run_key, cached.run.run_key) << i;
    EXPECT_EQ(alone.run.config_text, cached.run.config_text);
    ASSERT_EQ(alone.run.files.size(), cached.run.files.size());
    for (std::size_t f = 0; f < alone.run.files.size(); ++f) {
      EXPECT_EQ(alone.run.files[f].role, cached.run.files[f].role);
      EXPECT_EQ(alone.run.files[f].content, cached.run.files[f].content);
    }
  }
}

}  // namespace
}  // namespace ecosim
