#include "eval/campaign.hpp"

#include "eval/campaign_keys.hpp"
#include "util/rng.hpp"

namespace ecosim {

Campaign load_campaign(const std::filesystem::path& path) {
  const YamlReader root = YamlReader::load_file(path);
  Campaign c;
  c.file = path;
  c.name = path.stem().string();
  for (int n = 0; n <= 30; ++n) c.cars.push_back(n);  // [paper] n_c = 0..30
  campaign_keys().read(root, c);
  return c;
}

std::uint64_t cell_seed(std::uint64_t campaign_seed, int cars) {
  Rng r = Rng::for_stream(campaign_seed, static_cast<std::uint64_t>(cars));
  return r.next() >> 11;  // 53 bits: a seed the experiment file could also hold
}

std::string campaign_key(const Campaign& c) {
  return campaign_keys().yaml(c, {"name", "episodes_per_cell", "checks", "record.out"});
}

}  // namespace ecosim
