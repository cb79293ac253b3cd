#pragma once
// Policies by name, as written in an experiment file: "level0", "random", "constant:<action>"
// (e.g. constant:maintain). Trained policy files come with the training issue.
#include <memory>
#include <string>

#include "policy/policy.hpp"

namespace ecosim {

// `observations`: 11 for level-k drivers, 13 for the ego. `where` prefixes errors
// (e.g. "exp.yaml: ego.policy").
std::shared_ptr<const Policy> make_policy(const std::string& spec, int observations,
                                          const std::string& where);

}  // namespace ecosim
