#include "training/training_config_keys.hpp"

#include <limits>

#include "experiment/experiment_config_keys.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

using Table = KeyTable<TrainingConfig>;

void add_training_keys(Table& t) {
  t.string("training.name", ECOSIM_FIELD(name), "the policy's name").required = true;
  t.whole("training.observations", 1, kMaxCount, ECOSIM_FIELD(observations),
          "11 (level-k, AV w/o e) or 13 (AV w/ e)")
      .required = true;
  t.whole("training.min_visits", 0, 1000000000, ECOSIM_FIELD(min_visits),
          "n: observations visited fewer times are left to level-0");
  t.whole("training.block_episodes", 1, kMaxCount, ECOSIM_FIELD(block_episodes),
          "episodes per learning-curve row");
  t.whole("training.checkpoint_episodes", 1, kMaxCount, ECOSIM_FIELD(checkpoint_episodes),
          "episodes between checkpoints, a multiple of block_episodes");
  t.path("training.policy", ECOSIM_FIELD(policy_out), "the policy file written at the end")
      .required = true;
  t.path("training.checkpoint", ECOSIM_FIELD(checkpoint),
         "the checkpoint file (default: the policy file's path + .checkpoint)");
  t.number("training.learner.epsilon", 1e-9, 1, ECOSIM_FIELD(learner.epsilon),
           "eps of the policy step (1.29)");
  t.number("training.learner.gamma0", 0, 1, ECOSIM_FIELD(learner.gamma0), "gamma_t at t = 0");
  t.number("training.learner.gamma_tau_steps", 1, 1e15, ECOSIM_FIELD(learner.gamma_tau_steps),
           "steps until 1 - gamma_t has halved");
  t.number("training.learner.trace_threshold", 0, 1, ECOSIM_FIELD(learner.trace_threshold),
           "traces with beta K below this are cut");
  t.choice<bool>("training.learner.rbar_correction", {{"off", false}, {"on", true}},
                 ECOSIM_FIELD(learner.rbar_correction),
                 "correct V and Q for changes of Rbar (Jaakkola et al.), exactly and lazily");
  t.choice<PolicyStep>("training.learner.policy_step",
                       {{"visited", PolicyStep::Visited}, {"all", PolicyStep::All}},
                       ECOSIM_FIELD(learner.policy_step),
                       "where (1.29) is applied each step: the visited observation or all");
  t.choice<GreedySet>("training.learner.greedy_set",
                      {{"tried", GreedySet::Tried}, {"all", GreedySet::All}},
                      ECOSIM_FIELD(learner.greedy_set),
                      "the actions (1.30) takes the argmax over: tried in o, or all seven");
}

void add_training_checks(Table& t) {
  t.check([](const YamlReader& root, TrainingConfig& c) {
    if (c.observations != kLevelKObservations && c.observations != kAvObservations) {
      root.child("training").fail("observations", "11 or 13", std::to_string(c.observations));
    }
  });
  t.check([](const YamlReader& root, TrainingConfig& c) {
    if (c.checkpoint_episodes % c.block_episodes != 0) {
      root.child("training")
          .fail("checkpoint_episodes",
                "a multiple of block_episodes (" + std::to_string(c.block_episodes) + ")",
                std::to_string(c.checkpoint_episodes));
    }
  });
  // Not a check: the checkpoint's default follows the policy path.
  t.check([](const YamlReader&, TrainingConfig& c) {
    if (c.checkpoint.empty()) c.checkpoint = c.policy_out.string() + ".checkpoint";
  });
  t.check([](const YamlReader& root, TrainingConfig& c) {
    if (c.experiment.sumocfg.empty()) {
      root.fail("scenario", "the .sumocfg of the training scenario", "no such key");
    }
    if (c.experiment.out.empty()) {
      root.fail("record", "record.out, the database for the learning curves", "none");
    }
  });
}

Table make_training_keys() {
  Table t;
  t.include(experiment_keys(), ECOSIM_FIELD(experiment));
  add_training_keys(t);
  add_training_checks(t);
  return t;
}

}  // namespace

const KeyTable<TrainingConfig>& training_keys() {
  static const Table table = make_training_keys();
  return table;
}

}  // namespace ecosim
