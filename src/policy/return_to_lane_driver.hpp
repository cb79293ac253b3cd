#pragma once
// The paper's safety add-on (section 1.5.2.2; issue 20): "the autonomous vehicle may be commanded
// to go back to its original lane when either of the above two cases is detected". It wraps any ego
// driver (a tabular policy or the FSM). While the ego changes lane, if one of the two problem
// scenarios is starting (problem_scenario_starting: the classifier's definitions applied to the
// states at the decision step), the change is given up:
//  - at the step it would start (the wrapped driver asks for a move from a lane centre): it does
//    not start, the ego keeps its lane at the speed the wrapped driver chose (a move action
//    keeps the speed: it is carried out as maintain);
//  - in the middle of a change of 2 s (the ego on the lane line): the ego is commanded back to the
//    lane it came from, at the speed the wrapped driver chose (SUMO takes it back within the step,
//    docs/world.md).
// Either counts as one abort (DriverCommand::addon_abort, the episode's ego_addon_aborts).
#include <memory>

#include "driving/problem_scenarios.hpp"
#include "policy/driver.hpp"

namespace ecosim {

class ReturnToLaneDriver final : public Driver {
 public:
  ReturnToLaneDriver(std::unique_ptr<Driver> inner, ProblemScenarioThresholds thresholds)
      : inner_(std::move(inner)), thresholds_(thresholds) {}
  void begin_episode() override { inner_->begin_episode(); }
  DriverCommand decide(const DriverView& v, Rng& rng) override;
  bool reports_modes() const override { return inner_->reports_modes(); }

 private:
  std::unique_ptr<Driver> inner_;
  ProblemScenarioThresholds thresholds_;
};

}  // namespace ecosim
