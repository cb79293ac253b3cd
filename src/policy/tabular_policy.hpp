#pragma once
// A tabular stochastic policy pi(o, a) over discrete observations, holding only the states it has
// a row for (visited states); every other state gets the fallback policy (level-0 after training,
// spec section 4). The learner (next issue) fills the rows.
#include <cstdint>
#include <memory>
#include <unordered_map>

#include "policy/policy.hpp"

namespace ecosim {

class TabularPolicy final : public Policy {
 public:
  using Row = std::array<float, kActionCount>;
  TabularPolicy(std::string name, int observations, std::shared_ptr<const Policy> fallback);

  std::string name() const override { return name_; }
  int observation_count() const override { return observations_; }
  Action act(const Observation& obs, ActionMask mask, Rng& rng) const override;
  PolicyChoice choose(const Observation& obs, ActionMask mask, Rng& rng) const override;

  void set_row(std::uint32_t observation_index, const Row& probabilities);
  const Row* row(std::uint32_t observation_index) const;
  std::size_t size() const { return rows_.size(); }

 private:
  std::string name_;
  int observations_;
  std::shared_ptr<const Policy> fallback_;
  std::unordered_map<std::uint32_t, Row> rows_;
};

}  // namespace ecosim
