#include "experiment/episode_setup.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/ring_states.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

ExperimentConfig config() {
  ExperimentConfig c;
  c.cars_min = 21;
  c.cars_max = 30;
  return c;
}

EpisodeSpec draw(const ExperimentConfig& c, std::uint64_t seed, int k) {
  Rng rng = Rng::for_stream(seed, static_cast<std::uint64_t>(k));
  return draw_episode(c, test::ring3(), test::kCar, k, rng);
}

TEST(EpisodeSetup, SameSeedAndIndexGiveTheSameEpisodeWhateverTheOrder) {
  const auto c = config();
  const auto a5 = draw(c, 9, 5);
  draw(c, 9, 3);  // another episode in between changes nothing
  const auto b5 = draw(c, 9, 5);
  ASSERT_EQ(a5.placements.size(), b5.placements.size());
  for (std::size_t i = 0; i < a5.placements.size(); ++i) {
    EXPECT_EQ(a5.placements[i].s, b5.placements[i].s);
    EXPECT_EQ(a5.placements[i].lane, b5.placements[i].lane);
    EXPECT_EQ(a5.placements[i].speed, b5.placements[i].speed);
  }
  EXPECT_EQ(a5.levels, b5.levels);
  EXPECT_EQ(a5.soc_start_pct, b5.soc_start_pct);
  EXPECT_NE(draw(c, 9, 6).soc_start_pct, a5.soc_start_pct);
  EXPECT_NE(draw(c, 10, 5).soc_start_pct, a5.soc_start_pct);
}

TEST(EpisodeSetup, RespectsRangesAndGaps) {
  const auto c = config();
  std::array<int, 3> levels{};
  for (int k = 0; k < 200; ++k) {
    const auto e = draw(c, 1, k);
    ASSERT_GE(e.cars, 21);
    ASSERT_LE(e.cars, 30);
    ASSERT_EQ(e.placements.size(), static_cast<std::size_t>(e.cars) + 1);
    EXPECT_TRUE(e.placements[0].ego);
    EXPECT_EQ(e.levels[0], kEgoLevel);
    EXPECT_GE(e.soc_start_pct, 15);
    EXPECT_LE(e.soc_start_pct, 90);
    for (std::size_t i = 0; i < e.placements.size(); ++i) {
      const auto& p = e.placements[i];
      ASSERT_GE(p.speed, 20);
      ASSERT_LE(p.speed, 25);
      ASSERT_GE(p.s, 0);
      ASSERT_LT(p.s, test::kRing);
      for (std::size_t j = 0; j < i; ++j) {
        const auto& q = e.placements[j];
        if (q.lane == p.lane) {
          ASSERT_GE(std::abs(ring_delta(q.s, p.s, test::kRing)), test::kCar + 10.0);
        }
      }
      if (i > 0) ++levels[static_cast<std::size_t>(e.levels[i])];
    }
  }
  const double total = levels[0] + levels[1] + levels[2];
  EXPECT_NEAR(levels[0] / total, 0.15, 0.03);
  EXPECT_NEAR(levels[1] / total, 0.55, 0.03);
  EXPECT_NEAR(levels[2] / total, 0.30, 0.03);
}

TEST(EpisodeSetup, ImpossiblePackingIsAnInputError) {
  auto c = config();
  c.cars_min = c.cars_max = 120;  // 121 cars need 121 * 16 m > 3 * 500 m
  EXPECT_THROW(draw(c, 1, 0), InputError);
}

}  // namespace
}  // namespace ecosim
