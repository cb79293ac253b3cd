#include "policy/policy.hpp"

namespace ecosim {

Action sample_masked(const float* p, ActionMask mask, Rng& rng) {
  double total = 0;
  for (int a = 0; a < kActionCount; ++a) {
    if (mask.allowed(static_cast<Action>(a))) total += p[a];
  }
  if (!(total > 0)) return Action::Maintain;
  double u = rng.uniform() * total;
  int last = 0;
  for (int a = 0; a < kActionCount; ++a) {
    if (!mask.allowed(static_cast<Action>(a)) || p[a] <= 0) continue;
    last = a;
    u -= p[a];
    if (u < 0) return static_cast<Action>(a);
  }
  return static_cast<Action>(last);  // rounding left u at about 0
}

double masked_probability(const float* p, ActionMask mask, Action a) {
  double total = 0;
  for (int b = 0; b < kActionCount; ++b) {
    if (mask.allowed(static_cast<Action>(b))) total += p[b];
  }
  if (!(total > 0)) return a == Action::Maintain ? 1.0 : 0.0;  // sample_masked's fallback
  return mask.allowed(a) ? p[static_cast<int>(a)] / total : 0.0;
}

Action UniformRandomPolicy::act(const Observation&, ActionMask mask, Rng& rng) const {
  auto k = static_cast<int>(rng.below(static_cast<std::uint64_t>(mask.count())));
  for (int a = 0; a < kActionCount; ++a) {
    if (mask.allowed(static_cast<Action>(a)) && k-- == 0) return static_cast<Action>(a);
  }
  return Action::Maintain;
}

std::string ConstantPolicy::name() const { return "constant:" + std::string(action_name(action_)); }

Action ConstantPolicy::act(const Observation&, ActionMask mask, Rng&) const {
  return mask.allowed(action_) ? action_ : Action::Maintain;
}

}  // namespace ecosim
