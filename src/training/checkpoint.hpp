#pragma once
// Training checkpoints: the learner's tables (traces are zero between episodes), its step count
// and reward sum, and how many episodes are done, tied to the training configuration that made
// them. Same binary conventions as policy files (util/binary_io.hpp), magic "ECOSIMCK".
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "rl/jaakkola_learner.hpp"

namespace ecosim {

void write_checkpoint(const std::filesystem::path& path, const std::string& identity,
                      std::uint64_t episodes_done, const JaakkolaLearner& learner);
// Restores `learner` and returns the episodes done; empty if the file does not exist. Throws
// InputError if it is corrupt or was made by another configuration.
std::optional<std::uint64_t> read_checkpoint(const std::filesystem::path& path,
                                             const std::string& identity, JaakkolaLearner& learner);

}  // namespace ecosim
