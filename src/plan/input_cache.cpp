#include "plan/input_cache.hpp"

#include "experiment/policy_factory.hpp"
#include "sumo/scenario_files.hpp"
#include "util/text_file.hpp"

namespace ecosim {

const std::string& InputCache::text(const std::filesystem::path& path) {
  auto it = texts_.find(path);
  if (it == texts_.end()) it = texts_.emplace(path, read_text_file(path)).first;
  return it->second;
}

const VehicleFile& InputCache::vehicle(const std::filesystem::path& path) {
  auto it = vehicles_.find(path);
  if (it == vehicles_.end()) it = vehicles_.emplace(path, load_vehicle_file(path)).first;
  return it->second;
}

const std::vector<InputFile>& InputCache::scenario(const std::filesystem::path& sumocfg) {
  auto it = scenarios_.find(sumocfg);
  if (it == scenarios_.end()) {
    std::vector<InputFile> files;
    for (const auto& f : scenario_files(sumocfg)) {
      files.push_back({"scenario:" + std::to_string(files.size()), f, text(f)});
    }
    it = scenarios_.emplace(sumocfg, std::move(files)).first;
  }
  return it->second;
}

std::shared_ptr<const Policy> InputCache::policy(const std::string& spec, int observations,
                                                 const std::string& where) {
  if (is_builtin_policy(spec)) return make_policy(spec, observations, where);
  const auto key = std::make_pair(spec, observations);
  auto it = policies_.find(key);
  if (it == policies_.end())
    it = policies_.emplace(key, make_policy(spec, observations, where)).first;
  return it->second;
}

InputFile InputCache::policy_input(const std::string& role, const std::filesystem::path& path) {
  auto it = policy_inputs_.find(path);
  if (it == policy_inputs_.end()) {
    it = policy_inputs_.emplace(path, ecosim::policy_input(role, path)).first;
  }
  InputFile f = it->second;
  f.role = role;
  return f;
}

}  // namespace ecosim
