#include "experiment/episode_setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

// Every vehicle's same-lane bumper gap is at least the minimum (up to rounding).
void expect_gaps(const EpisodeSpec& e, double spacing) {
  for (std::size_t i = 0; i < e.placements.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const auto& p = e.placements[i];
      const auto& q = e.placements[j];
      if (q.lane == p.lane) {
        ASSERT_GE(std::abs(ring_delta(q.s, p.s, test::kRing)), spacing - 1e-9) << i << " " << j;
      }
    }
  }
}

TEST(EpisodeSetup, ImpossiblePackingIsAnInputError) {
  auto c = config();
  c.cars_min = c.cars_max = 120;  // 121 cars need 121 * 16 m > 3 * 500 m
  EXPECT_THROW(draw(c, 1, 0), InputError);
  EXPECT_EQ(ring_capacity(test::ring3(), test::kCar, 10), 93);  // 3 lanes x floor(500 / 16)
  c.cars_min = 0;
  c.cars_max = 93;
  try {
    check_ring_capacity(c, test::ring3(), test::kCar);
    FAIL() << "93 cars and the ego accepted on a ring for 93";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("traffic.cars: expected at most 92 cars"),
              std::string::npos)
        << e.what();
  }
  c.cars_max = 92;
  EXPECT_NO_THROW(check_ring_capacity(c, test::ring3(), test::kCar));
}

// Placing one vehicle at a time jams at about 71 of the 93 that fit (issue 12: `--cars 50-72`
// failed in the ninth episode); the redraw places any number that fits, up to full lanes.
TEST(EpisodeSetup, PlacesAnyNumberOfVehiclesThatFits) {
  auto c = config();
  for (const int cars : {72, 85, 92}) {
    c.cars_min = c.cars_max = cars;
    for (int k = 0; k < 30; ++k) {
      const auto e = draw(c, 3, k);
      ASSERT_EQ(e.placements.size(), static_cast<std::size_t>(cars) + 1);
      EXPECT_TRUE(e.placements[0].ego);
      for (std::size_t i = 1; i < e.placements.size(); ++i) EXPECT_FALSE(e.placements[i].ego);
      for (const auto& p : e.placements) {
        ASSERT_GE(p.s, 0);
        ASSERT_LT(p.s, test::kRing);
        ASSERT_GE(p.speed, 20);
        ASSERT_LE(p.speed, 25);
      }
      expect_gaps(e, test::kCar + 10.0);
      const auto again = draw(c, 3, k);  // deterministic as ever
      EXPECT_EQ(again.placements[5].s, e.placements[5].s);
    }
  }
}

}  // namespace
}  // namespace ecosim
