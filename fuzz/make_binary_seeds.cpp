// Writes small policy files and training checkpoints into CORPUS/policy_file and
// CORPUS/checkpoint with the project's own writers, each without its CRC-32 trailer (the fuzz
// feeds append it, fuzz/feed/fuzz_input.hpp). The shipped policies are 170-220 KB each, too big
// for a corpus.
//   make_binary_seeds CORPUS
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "fuzz/feed/checkpoint_feed.hpp"
#include "policy/policy_file.hpp"
#include "training/checkpoint.hpp"
#include "util/text_file.hpp"

namespace {

using namespace ecosim;
namespace fs = std::filesystem;

void keep_without_checksum(const fs::path& written, const fs::path& seed) {
  const std::string bytes = read_text_file(written);
  fs::create_directories(seed.parent_path());
  std::ofstream(seed, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() - 4));
  fs::remove(written);
  std::cout << seed.string() << " (" << bytes.size() - 4 << " bytes)\n";
}

PolicyFileContents policy(std::uint32_t observations, std::uint32_t states) {
  PolicyFileContents c;
  c.header.observations = observations;
  c.header.min_visits = 20;
  c.header.seed = 7;
  c.header.episodes = 100;
  c.header.name = observations == 13 ? "av_with_e" : "level1";
  c.header.ecosim_revision = "seed";
  c.header.training_config = "seed: 7\n";
  for (std::uint32_t i = 0; i < states; ++i) {
    PolicyFileState s{};
    s.observation = i * 97;
    s.visits = 20 + i;
    s.pi.fill(0.0f);
    s.pi[i % kActionCount] = 0.5f;
    s.pi[(i + 3) % kActionCount] += 0.5f;
    c.states.push_back(s);
  }
  return c;
}

void checkpoint(const fs::path& dir, const std::string& name, JaakkolaParams params, int steps) {
  JaakkolaLearner learner(params);
  learner.begin_episode();
  for (int t = 0; t < steps; ++t) {
    learner.update(static_cast<std::uint32_t>(t % 5) * 11, static_cast<Action>(t % kActionCount),
                   t % 3 == 0 ? -1.0 : 0.5);
  }
  const fs::path tmp = dir / (name + ".tmp-full");
  write_checkpoint(tmp, fuzz::kFuzzCheckpointIdentity, 3, learner);
  keep_without_checksum(tmp, dir / name);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_binary_seeds CORPUS\n";
    return 2;
  }
  const fs::path corpus = argv[1];
  const fs::path policies = corpus / "policy_file";
  fs::create_directories(policies);
  for (const auto& [name, obs, states] : {std::tuple{"level1-3-states", 11u, 3u},
                                          {"av-13-obs-5-states", 13u, 5u},
                                          {"empty", 11u, 0u}}) {
    const fs::path tmp = policies / (std::string(name) + ".tmp-full");
    write_policy_file(tmp, policy(obs, states));
    keep_without_checksum(tmp, policies / name);
  }
  const fs::path checkpoints = corpus / "checkpoint";
  fs::create_directories(checkpoints);
  checkpoint(checkpoints, "visited-12-steps", {}, 12);
  JaakkolaParams all;
  all.policy_step = PolicyStep::All;
  all.rbar_correction = true;
  checkpoint(checkpoints, "all-rbar-30-steps", all, 30);
  checkpoint(checkpoints, "no-steps", {}, 0);
  return 0;
}
