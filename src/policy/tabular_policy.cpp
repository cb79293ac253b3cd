#include "policy/tabular_policy.hpp"

#include <cmath>

#include "util/errors.hpp"

namespace ecosim {

TabularPolicy::TabularPolicy(std::string name, int observations,
                             std::shared_ptr<const Policy> fallback)
    : name_(std::move(name)), observations_(observations), fallback_(std::move(fallback)) {}

Action TabularPolicy::act(const Observation& obs, ActionMask mask, Rng& rng) const {
  const auto it = rows_.find(obs.index());
  if (it == rows_.end()) return fallback_->act(obs, mask, rng);
  return sample_carried_out(it->second.data(), mask, rng);
}

PolicyChoice TabularPolicy::choose(const Observation& obs, ActionMask mask, Rng& rng) const {
  const auto it = rows_.find(obs.index());
  if (it == rows_.end()) {
    PolicyChoice c = fallback_->choose(obs, mask, rng);
    c.source = PolicySource::Fallback;
    return c;
  }
  const Action a = sample_carried_out(it->second.data(), mask, rng);
  return {a, carried_out_probability(it->second.data(), mask, a), PolicySource::Kept};
}

void TabularPolicy::set_row(std::uint32_t observation_index, const Row& p) {
  double total = 0;
  for (float x : p) {
    if (!(x >= 0) || !std::isfinite(x)) throw Error(name_ + ": negative or non-finite probability");
    total += x;
  }
  if (!(total > 0)) throw Error(name_ + ": a policy row needs positive mass");
  rows_[observation_index] = p;
}

const TabularPolicy::Row* TabularPolicy::row(std::uint32_t observation_index) const {
  const auto it = rows_.find(observation_index);
  return it == rows_.end() ? nullptr : &it->second;
}

}  // namespace ecosim
