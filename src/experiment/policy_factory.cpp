#include "experiment/policy_factory.hpp"

#include <cstdio>

#include "policy/level0_policy.hpp"
#include "policy/policy_file.hpp"
#include "util/binary_io.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"
#include "util/text_file.hpp"

namespace ecosim {

std::shared_ptr<const Policy> make_policy(const std::string& spec, int observations,
                                          const std::string& where) {
  if (!is_builtin_policy(spec)) {
    try {
      require_regular_if_exists(spec, "");
    } catch (const InputError& e) {  // a FIFO, a device, a symlink loop: say which key named it
      throw InputError(where + ": " + e.what());
    }
    if (!file_exists(spec)) {
      throw InputError(where +
                       ": expected a policy: level0, random, constant:<action> or a policy "
                       "file, found '" +
                       spec + "' (no such file)");
    }
    return load_policy(spec, observations, std::make_shared<Level0Policy>());
  }
  if (observations == 0) observations = kAvObservations;  // the ego observes all 13
  if (spec == "level0") return std::make_shared<Level0Policy>(observations);
  if (spec == "random") return std::make_shared<UniformRandomPolicy>();
  if (spec.rfind("constant:", 0) == 0) {
    const std::string name = spec.substr(9);
    for (int a = 0; a < kActionCount; ++a) {
      if (action_name(static_cast<Action>(a)) == name) {
        return std::make_shared<ConstantPolicy>(static_cast<Action>(a));
      }
    }
    throw InputError(where +
                     ": expected constant:<action> with an action among maintain, "
                     "accelerate, decelerate, hard_accelerate, hard_decelerate, move_left, "
                     "move_right, found '" +
                     spec + "'");
  }
  throw InputError(where + ": expected a policy: level0, random or constant:<action>, found '" +
                   spec + "'");
}

InputFile policy_input(const std::string& role, const std::filesystem::path& path) {
  const std::string bytes = read_text_file(path);
  const PolicyFileContents c = read_policy_file(path);
  // The CRC of everything before the file's 4-byte CRC trailer (the file's own check value): a CRC
  // over the whole file, trailer included, is the same constant for every intact file.
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x", crc32_of(bytes.data(), bytes.size() - 4));
  return {role, path,
          "policy file crc32 " + std::string(crc) + ", " + std::to_string(bytes.size()) +
              " bytes, name " + c.header.name + ", " + std::to_string(c.header.observations) +
              " observations, seed " + std::to_string(c.header.seed) + ", " +
              std::to_string(c.header.episodes) + " episodes, " + std::to_string(c.states.size()) +
              " states, ecosim " + c.header.ecosim_revision + "\n"};
}

bool is_builtin_policy(const std::string& spec) {
  return spec == "level0" || spec == "random" || spec == "fsm" || spec.rfind("constant:", 0) == 0;
}

}  // namespace ecosim
