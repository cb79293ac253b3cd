#include "experiment/experiment_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "config/yaml_reader.hpp"
#include "experiment/policy_factory.hpp"
#include "util/errors.hpp"
#include "util/number_text.hpp"

namespace ecosim {
namespace {

constexpr double kBig = 1e9;

void read_traffic(const YamlReader& t, ExperimentConfig& c) {
  t.expect_keys({"cars", "mix", "policies"});
  const auto cars = t.range_or("cars", 0, 200, {c.cars_min, c.cars_max});
  if (cars.first != std::floor(cars.first) || cars.second != std::floor(cars.second)) {
    t.fail("cars", "whole numbers of cars",
           number_text(cars.first) + ", " + number_text(cars.second));
  }
  c.cars_min = static_cast<int>(cars.first);
  c.cars_max = static_cast<int>(cars.second);
  const YamlReader mix = t.child_or_empty("mix");
  mix.expect_keys({"level0", "level1", "level2"});
  if (mix.has("level0") || mix.has("level1") || mix.has("level2")) {
    c.mix = {mix.number_in("level0", 0, 1), mix.number_in("level1", 0, 1),
             mix.number_in("level2", 0, 1)};
    const double sum = c.mix[0] + c.mix[1] + c.mix[2];
    if (std::abs(sum - 1.0) > 1e-9) t.fail("mix", "shares that sum to 1", number_text(sum));
  }
  const YamlReader pol = t.child_or_empty("policies");
  pol.expect_keys({"level0", "level1", "level2"});
  for (int k = 0; k < 3; ++k) {
    const std::string key = "level" + std::to_string(k);
    c.level_policy[static_cast<std::size_t>(k)] =
        read_policy_spec(pol, key, c.level_policy[static_cast<std::size_t>(k)]);
  }
}

void read_ego(const YamlReader& e, ExperimentConfig& c) {
  e.expect_keys({"policy", "soc_start_pct", "vehicle"});
  c.ego_policy = read_policy_spec(e, "policy", c.ego_policy);
  std::tie(c.soc_start_min_pct, c.soc_start_max_pct) =
      e.range_or("soc_start_pct", 0, 100, {c.soc_start_min_pct, c.soc_start_max_pct});
  if (e.has("vehicle")) c.vehicle = e.file_path("vehicle");
}

void read_kinematics(const YamlReader& k, Kinematics& m) {
  k.expect_keys({"speed_min_mps", "speed_max_mps", "accel_mps2", "hard_accel_mps2"});
  m.speed_min_mps = k.number_in_or("speed_min_mps", 0, 100, m.speed_min_mps);
  m.speed_max_mps = k.number_in_or("speed_max_mps", 0, 100, m.speed_max_mps);
  m.accel_mps2 = k.number_in_or("accel_mps2", 0, 20, m.accel_mps2);
  m.hard_accel_mps2 = k.number_in_or("hard_accel_mps2", 0, 20, m.hard_accel_mps2);
  if (!(m.speed_max_mps > m.speed_min_mps)) {
    k.fail("speed_max_mps", "a value above speed_min_mps", number_text(m.speed_max_mps));
  }
}

void read_observation(const YamlReader& o, ObservationParams& p) {
  o.expect_keys({"close_m", "nominal_m", "rate_mps", "horizon_m", "av_speed_low_mps",
                 "av_speed_medium_mps", "av_soc_low_pct", "av_soc_medium_pct"});
  p.close_m = o.number_in_or("close_m", 0, kBig, p.close_m);
  p.nominal_m = o.number_in_or("nominal_m", 0, kBig, p.nominal_m);
  p.rate_mps = o.number_in_or("rate_mps", 0, kBig, p.rate_mps);
  p.horizon_m = o.number_in_or("horizon_m", 0, kBig, p.horizon_m);
  p.av_speed_low_mps = o.number_in_or("av_speed_low_mps", 0, 100, p.av_speed_low_mps);
  p.av_speed_medium_mps = o.number_in_or("av_speed_medium_mps", 0, 100, p.av_speed_medium_mps);
  p.av_soc_low_pct = o.number_in_or("av_soc_low_pct", 0, 100, p.av_soc_low_pct);
  p.av_soc_medium_pct = o.number_in_or("av_soc_medium_pct", 0, 100, p.av_soc_medium_pct);
  if (!(p.nominal_m > p.close_m))
    o.fail("nominal_m", "a value above close_m", number_text(p.nominal_m));
}

void read_reward(const YamlReader& r, RewardParams& p) {
  r.expect_keys({"w1", "w2", "w3", "w4", "w5", "nominal_speed_mps", "nominal_accel_mps2",
                 "energy_floor_j", "energy_rate_clip"});
  p.w1 = r.number_in_or("w1", 0, kBig, p.w1);
  p.w2 = r.number_in_or("w2", 0, kBig, p.w2);
  p.w3 = r.number_in_or("w3", 0, kBig, p.w3);
  p.w4 = r.number_in_or("w4", 0, kBig, p.w4);
  p.w5 = r.number_in_or("w5", 0, kBig, p.w5);
  p.nominal_speed_mps = r.number_in_or("nominal_speed_mps", 0, 100, p.nominal_speed_mps);
  p.nominal_accel_mps2 = r.number_in_or("nominal_accel_mps2", 1e-6, 100, p.nominal_accel_mps2);
  p.energy_floor_j = r.number_in_or("energy_floor_j", 0, kBig, p.energy_floor_j);
  p.energy_rate_clip = r.number_in_or("energy_rate_clip", 0, kBig, p.energy_rate_clip);
}

}  // namespace

ExperimentConfig load_experiment_config(const std::filesystem::path& path, bool training_section) {
  const YamlReader y = YamlReader::load_file(path);
  if (training_section) {
    y.expect_keys({"scenario", "seed", "episodes", "episode_steps", "traffic", "ego",
                   "initial_state", "kinematics", "observation", "reward", "record", "training"});
  } else {
    y.expect_keys({"scenario", "seed", "episodes", "episode_steps", "traffic", "ego",
                   "initial_state", "kinematics", "observation", "reward", "record"});
  }
  ExperimentConfig c;
  c.file = path;
  if (y.has("scenario")) c.sumocfg = y.file_path("scenario");
  if (y.has("seed")) {
    const double s = y.number_in("seed", 0, 9007199254740992.0);  // exact in a double
    if (s != std::floor(s)) y.fail("seed", "a whole number >= 0", number_text(s));
    c.seed = static_cast<std::uint64_t>(s);
  }
  if (y.has("episodes")) c.episodes = static_cast<int>(y.positive_integer("episodes"));
  if (y.has("episode_steps"))
    c.episode_steps = static_cast<int>(y.positive_integer("episode_steps"));
  read_traffic(y.child_or_empty("traffic"), c);
  read_ego(y.child_or_empty("ego"), c);
  const YamlReader init = y.child_or_empty("initial_state");
  init.expect_keys({"min_gap_m", "speed_mps"});
  c.initial_min_gap_m = init.number_in_or("min_gap_m", 0, 1000, c.initial_min_gap_m);
  std::tie(c.initial_speed_min_mps, c.initial_speed_max_mps) =
      init.range_or("speed_mps", 0, 100, {c.initial_speed_min_mps, c.initial_speed_max_mps});
  read_kinematics(y.child_or_empty("kinematics"), c.kinematics);
  read_observation(y.child_or_empty("observation"), c.observation);
  read_reward(y.child_or_empty("reward"), c.reward);
  const YamlReader rec = y.child_or_empty("record");
  rec.expect_keys({"steps", "out"});
  const std::string steps = rec.string_or("steps", "all");
  if (steps == "all") {
    c.record_steps = RecordSteps::All;
  } else if (steps == "none") {
    c.record_steps = RecordSteps::None;
  } else {
    rec.fail("steps", "'all' or 'none'", "'" + steps + "'");
  }
  if (rec.has("out")) c.out = rec.file_path("out");
  return c;
}

void validate_experiment_config(const ExperimentConfig& c) {
  const std::string where = c.file.string() + ": ";
  if (c.vehicle.empty())
    throw InputError(where + "ego.vehicle: expected a vehicle file, found none");
  if (c.episodes <= 0) throw InputError(where + "episodes: expected a number > 0");
  if (c.episode_steps <= 0) throw InputError(where + "episode_steps: expected a number > 0");
  const auto& k = c.kinematics;
  if (c.initial_speed_min_mps < k.speed_min_mps || c.initial_speed_max_mps > k.speed_max_mps) {
    throw InputError(where + "initial_state.speed_mps: expected a range within the speed bounds [" +
                     number_text(k.speed_min_mps) + ", " + number_text(k.speed_max_mps) + "]");
  }
}

std::string resolved_config_yaml(const ExperimentConfig& c) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  auto range = [&e](double lo, double hi) {
    e << YAML::Flow << YAML::BeginSeq << lo << hi << YAML::EndSeq;
  };
  e << YAML::BeginMap;
  if (!c.sumocfg.empty()) e << YAML::Key << "scenario" << YAML::Value << c.sumocfg.string();
  e << YAML::Key << "seed" << YAML::Value << c.seed;
  e << YAML::Key << "episodes" << YAML::Value << c.episodes;
  e << YAML::Key << "episode_steps" << YAML::Value << c.episode_steps;
  e << YAML::Key << "traffic" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "cars" << YAML::Value;
  range(c.cars_min, c.cars_max);
  e << YAML::Key << "mix" << YAML::Value << YAML::BeginMap;
  for (int k = 0; k < 3; ++k)
    e << YAML::Key << "level" + std::to_string(k) << YAML::Value
      << c.mix[static_cast<std::size_t>(k)];
  e << YAML::EndMap;
  e << YAML::Key << "policies" << YAML::Value << YAML::BeginMap;
  for (int k = 0; k < 3; ++k)
    e << YAML::Key << "level" + std::to_string(k) << YAML::Value
      << c.level_policy[static_cast<std::size_t>(k)];
  e << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "ego" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "policy" << YAML::Value << c.ego_policy;
  e << YAML::Key << "soc_start_pct" << YAML::Value;
  range(c.soc_start_min_pct, c.soc_start_max_pct);
  if (!c.vehicle.empty()) e << YAML::Key << "vehicle" << YAML::Value << c.vehicle.string();
  e << YAML::EndMap;
  e << YAML::Key << "initial_state" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "min_gap_m" << YAML::Value << c.initial_min_gap_m;
  e << YAML::Key << "speed_mps" << YAML::Value;
  range(c.initial_speed_min_mps, c.initial_speed_max_mps);
  e << YAML::EndMap;
  const auto& k = c.kinematics;
  e << YAML::Key << "kinematics" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "speed_min_mps" << YAML::Value << k.speed_min_mps;
  e << YAML::Key << "speed_max_mps" << YAML::Value << k.speed_max_mps;
  e << YAML::Key << "accel_mps2" << YAML::Value << k.accel_mps2;
  e << YAML::Key << "hard_accel_mps2" << YAML::Value << k.hard_accel_mps2;
  e << YAML::EndMap;
  const auto& o = c.observation;
  e << YAML::Key << "observation" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "close_m" << YAML::Value << o.close_m;
  e << YAML::Key << "nominal_m" << YAML::Value << o.nominal_m;
  e << YAML::Key << "rate_mps" << YAML::Value << o.rate_mps;
  e << YAML::Key << "horizon_m" << YAML::Value << o.horizon_m;
  e << YAML::Key << "av_speed_low_mps" << YAML::Value << o.av_speed_low_mps;
  e << YAML::Key << "av_speed_medium_mps" << YAML::Value << o.av_speed_medium_mps;
  e << YAML::Key << "av_soc_low_pct" << YAML::Value << o.av_soc_low_pct;
  e << YAML::Key << "av_soc_medium_pct" << YAML::Value << o.av_soc_medium_pct;
  e << YAML::EndMap;
  const auto& r = c.reward;
  e << YAML::Key << "reward" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "w1" << YAML::Value << r.w1 << YAML::Key << "w2" << YAML::Value << r.w2;
  e << YAML::Key << "w3" << YAML::Value << r.w3 << YAML::Key << "w4" << YAML::Value << r.w4;
  e << YAML::Key << "w5" << YAML::Value << r.w5;
  e << YAML::Key << "nominal_speed_mps" << YAML::Value << r.nominal_speed_mps;
  e << YAML::Key << "nominal_accel_mps2" << YAML::Value << r.nominal_accel_mps2;
  e << YAML::Key << "energy_floor_j" << YAML::Value << r.energy_floor_j;
  e << YAML::Key << "energy_rate_clip" << YAML::Value << r.energy_rate_clip;
  e << YAML::EndMap;
  e << YAML::Key << "record" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "steps" << YAML::Value << (c.record_steps == RecordSteps::All ? "all" : "none");
  if (!c.out.empty()) e << YAML::Key << "out" << YAML::Value << c.out.string();
  e << YAML::EndMap << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace ecosim
