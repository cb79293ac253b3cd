#include "policy/policy.hpp"

namespace ecosim {

Action sample_carried_out(const float* p, ActionMask mask, Rng& rng) {
  double total = 0;
  for (int a = 0; a < kActionCount; ++a) total += p[a];
  double u = rng.uniform() * total;
  int last = 0;
  for (int a = 0; a < kActionCount; ++a) {
    if (p[a] <= 0) continue;
    last = a;
    u -= p[a];
    if (u < 0) return carried_out(static_cast<Action>(a), mask);
  }
  return carried_out(static_cast<Action>(last), mask);  // rounding left u at about 0
}

double carried_out_probability(const float* p, ActionMask mask, Action a) {
  if (!mask.allowed(a)) return 0.0;
  double total = 0;
  double mass = 0;  // of every drawn action that ends as `a`
  for (int b = 0; b < kActionCount; ++b) {
    total += p[b];
    if (carried_out(static_cast<Action>(b), mask) == a) mass += p[b];
  }
  return mass / total;
}

Action UniformRandomPolicy::act(const Observation&, ActionMask mask, Rng& rng) const {
  return carried_out(static_cast<Action>(rng.below(static_cast<std::uint64_t>(kActionCount))),
                     mask);
}

PolicyChoice UniformRandomPolicy::choose(const Observation& obs, ActionMask mask, Rng& rng) const {
  const Action a = act(obs, mask, rng);
  // Maintain carries the mass of every masked action too.
  const int ends_as_a = a == Action::Maintain ? 1 + (kActionCount - mask.count()) : 1;
  return {a, static_cast<double>(ends_as_a) / kActionCount};
}

std::string ConstantPolicy::name() const { return "constant:" + std::string(action_name(action_)); }

Action ConstantPolicy::act(const Observation&, ActionMask mask, Rng&) const {
  return mask.allowed(action_) ? action_ : Action::Maintain;
}

}  // namespace ecosim
