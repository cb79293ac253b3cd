#include "episode/ego_env.hpp"

#include "experiment/episode_setup.hpp"
#include "util/errors.hpp"

namespace ecosim {

// The ego's driver: carries out the action given to step (the rule of spec section 2: one that
// is not allowed is carried out as maintain), or lets the driver given to step_with decide, as
// that driver decides for the ego of `ecosim run` (from the same view, with the same stream).
class EgoEnv::ExternalEgo final : public Driver {
 public:
  explicit ExternalEgo(int count) : count_(count) {}
  void set(Action a, double probability, PolicySource source) {
    action_ = a;
    probability_ = probability;
    source_ = source;
    delegate_ = nullptr;
  }
  void set(Driver& d) { delegate_ = &d; }
  Action carried_out() const { return carried_; }
  void begin_episode() override { begun_ = nullptr; }
  DriverCommand decide(const DriverView& v, Rng& rng) override {
    if (delegate_ != nullptr) {
      if (begun_ != delegate_) {  // its episode starts at its first step (the FSM's state)
        delegate_->begin_episode();
        begun_ = delegate_;
      }
      const DriverCommand c = delegate_->decide(v, rng);
      carried_ = c.action;
      return c;
    }
    begun_ = nullptr;
    const Observation obs = driver_observation(v, /*av=*/true, count_);
    carried_ = v.mask.allowed(action_) ? action_ : Action::Maintain;
    return action_command(v, carried_, obs, probability_, source_);
  }

 private:
  int count_;
  Driver* delegate_ = nullptr;
  const Driver* begun_ = nullptr;  // the delegate whose episode has begun
  Action action_ = Action::Maintain, carried_ = Action::Maintain;
  double probability_ = 0;
  PolicySource source_ = PolicySource::None;
};

// Keeps the step rows when the plan records every step, and the last decision's reward.
class EgoEnv::StepSink final : public EpisodeSink {
 public:
  explicit StepSink(bool steps) : steps_(steps) {}
  bool wants_steps() const override { return steps_; }
  void on_ego_decision(const EgoDecision& d) override { reward_ = d.reward; }
  void on_episode(const EpisodeResult&) override {}
  const RewardComponents& reward() const { return reward_; }

 private:
  bool steps_;
  RewardComponents reward_;
};

EgoEnv::EgoEnv(Traffic& traffic, const Plan& plan, int observation_count)
    : traffic_(traffic),
      plan_(plan),
      observation_count_(observation_count),
      ego_(std::make_unique<ExternalEgo>(observation_count)),
      sink_(std::make_unique<StepSink>(plan.config.record_steps == RecordSteps::All)),
      loop_(std::make_unique<EpisodeLoop>(traffic, plan, *ego_)) {
  if (observation_count != kAvObservations && observation_count != kLevelKObservations) {
    throw InputError("observation count: expected 11 or 13, found " +
                     std::to_string(observation_count));
  }
}

EgoEnv::~EgoEnv() = default;

void EgoEnv::reset(int episode, std::optional<std::uint64_t> seed) {
  if (episode < 0) {
    throw InputError("episode: expected a whole number >= 0, found " + std::to_string(episode));
  }
  const ExperimentConfig& c = plan_.config;
  rng_ = Rng::for_stream(seed.value_or(c.seed), static_cast<std::uint64_t>(episode));
  const EpisodeSpec spec =
      draw_episode(c, traffic_.road(), traffic_.vehicle_length_m(), episode, rng_);
  loop_->begin(spec, rng_, *sink_);
  look();
  episode_ = episode;
  running_ = true;
  begun_ = true;
}

Rng& EgoEnv::rng() {
  if (episode_ < 0) throw Error("rng: no episode begun (reset first)");
  return loop_->ego_decision_rng();
}

void EgoEnv::look() {
  const double horizon = plan_.config.observation.horizon_m;
  loop_->with_ego_view([&](const DriverView& v) {
    observation_ = driver_observation(v, /*av=*/true, observation_count_);
    mask_ = v.mask;
    for (int k = 0; k < kNeighbourCount; ++k) {
      const NeighbourInfo& n = v.scan.n[static_cast<std::size_t>(k)];
      continuous_[static_cast<std::size_t>(2 * k)] =
          static_cast<float>(n.present ? n.gap_m : horizon);
      continuous_[static_cast<std::size_t>(2 * k + 1)] =
          static_cast<float>(n.present ? n.rate_mps : 0.0);
    }
    continuous_[10] = static_cast<float>(v.self.lane);
    continuous_[11] = static_cast<float>(v.self.speed);
    continuous_[12] = static_cast<float>(v.soc_pct);
  });
}

EgoStepResult EgoEnv::step(Action a, double probability, PolicySource source) {
  ego_->set(a, probability, source);
  return advance();
}

EgoStepResult EgoEnv::step_with(Driver& driver) {
  ego_->set(driver);
  return advance();
}

EgoStepResult EgoEnv::advance() {
  if (!running_) throw Error("step: no episode under way (reset first, or after it ended)");
  const bool more = loop_->step();
  running_ = more;
  look();
  EgoStepResult r;
  r.reward = sink_->reward();
  r.carried_out = ego_->carried_out();
  r.terminated = loop_->current().ego_collision_step.has_value();
  r.truncated = !more && !r.terminated;
  return r;
}

EpisodeResult EgoEnv::finish() {
  if (!begun_) throw Error("finish: no episode begun");
  running_ = begun_ = false;
  return loop_->finish();
}

}  // namespace ecosim
