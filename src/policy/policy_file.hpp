#pragma once
// The policy file format (docs/policy-file.md): a tabular stochastic policy over visited states
// only, with a header that says how it was made. Little-endian binary:
//   magic "ECOSIMPL" | u32 format version (1) | u32 observations (11 or 13) | u32 actions (7)
//   | u32 min_visits | u64 seed | u64 episodes | u64 states
//   | string name | string ecosim revision | string training configuration (YAML)
//   | states x { u32 observation index, u64 visits, f32 pi[7] }
//   | u32 CRC-32 (zlib) of everything before it
// where a string is a u32 byte count and the bytes. Loading checks every field.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "policy/tabular_policy.hpp"

namespace ecosim {

struct PolicyFileHeader {
  std::uint32_t format_version = 1;
  std::uint32_t observations = kLevelKObservations;
  std::uint32_t actions = kActionCount;
  std::uint32_t min_visits = 0;
  std::uint64_t seed = 0;
  std::uint64_t episodes = 0;
  std::string name;
  std::string ecosim_revision;
  std::string training_config;
};

struct PolicyFileState {
  std::uint32_t observation;
  std::uint64_t visits;
  TabularPolicy::Row pi;
};

struct PolicyFileContents {
  PolicyFileHeader header;
  std::vector<PolicyFileState> states;  // sorted by observation index
};

inline constexpr std::uint32_t kPolicyFormatVersion = 1;

// Writes atomically (a temporary file renamed into place).
void write_policy_file(const std::filesystem::path& path, const PolicyFileContents& c);
// Throws InputError naming the file and what is wrong: not a policy file, unknown version,
// truncated, checksum mismatch, an observation index outside the space, a bad row.
PolicyFileContents read_policy_file(const std::filesystem::path& path);
// A TabularPolicy from a file; states not in the file get `fallback`. `expected_observations`
// (11 or 13, or 0 for either) is checked against the header.
std::shared_ptr<const TabularPolicy> load_policy(const std::filesystem::path& path,
                                                 int expected_observations,
                                                 std::shared_ptr<const Policy> fallback);

}  // namespace ecosim
