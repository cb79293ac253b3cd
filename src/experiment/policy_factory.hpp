#pragma once
// Policies by name, as written in an experiment file: "level0", "random", "constant:<action>"
// (e.g. constant:maintain), or the path of a policy file (docs/policy-file.md), whose unvisited
// states get the level-0 rule.
#include <filesystem>
#include <memory>
#include <string>

#include "policy/policy.hpp"
#include "util/input_file.hpp"

namespace ecosim {

// `observations`: 11 for level-k drivers; 0 for the ego, which may use an 11- or a 13-observation
// policy (built-in policies then see all 13). `where` prefixes errors
// (e.g. "exp.yaml: ego.policy").
std::shared_ptr<const Policy> make_policy(const std::string& spec, int observations,
                                          const std::string& where);

// A policy file as a run's input: its path, and as content a line with its CRC-32, size and
// header (the binary itself stays in the file).
InputFile policy_input(const std::string& role, const std::filesystem::path& path);

// True for the built-in names; anything else is a policy file path.
bool is_builtin_policy(const std::string& spec);

}  // namespace ecosim
