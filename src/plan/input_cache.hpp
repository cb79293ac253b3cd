#pragma once
// What make_plan reads from files (the configuration, scenario and vehicle files, the policy
// files and their provenance), kept for the commands that make many plans from the same files: an
// evaluation campaign plans every cell, and again each time a process moves to another cell.
// Loading the three policy files of a cell was most of its 8 ms plan (docs/performance.md); with
// the cache each file is read and parsed once per process, and every plan of a command sees the
// same contents even if a file changes while it runs.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "config/vehicle_file.hpp"
#include "policy/policy.hpp"
#include "util/input_file.hpp"

namespace ecosim {

class InputCache {
 public:
  const std::string& text(const std::filesystem::path& path);
  const VehicleFile& vehicle(const std::filesystem::path& path);
  // The scenario's files (scenario_files) with their contents, roles "scenario:0", ...
  const std::vector<InputFile>& scenario(const std::filesystem::path& sumocfg);
  // make_policy; policy files are loaded once per (spec, observations), built-in policies are made
  // anew each time. `where` names the key in errors.
  std::shared_ptr<const Policy> policy(const std::string& spec, int observations,
                                       const std::string& where);
  // policy_input (the policy file's provenance line) under this role.
  InputFile policy_input(const std::string& role, const std::filesystem::path& path);

 private:
  std::map<std::filesystem::path, std::string> texts_;
  std::map<std::filesystem::path, VehicleFile> vehicles_;
  std::map<std::filesystem::path, std::vector<InputFile>> scenarios_;
  std::map<std::pair<std::string, int>, std::shared_ptr<const Policy>> policies_;
  std::map<std::filesystem::path, InputFile> policy_inputs_;
};

}  // namespace ecosim
