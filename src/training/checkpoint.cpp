#include "training/checkpoint.hpp"

#include <algorithm>
#include <vector>

#include "util/binary_io.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"

namespace ecosim {
namespace {
constexpr char kMagic[8] = {'E', 'C', 'O', 'S', 'I', 'M', 'C', 'K'};
// Version 2 adds the Rbar-correction masses and the lazy policy-step state of every entry.
constexpr std::uint32_t kVersion = 2;
// Bytes of one table entry as write_checkpoint writes it.
constexpr std::size_t kEntryBytes = 4 + 8 + 8 + 8 * kActionCount + 8 * kActionCount +
                                    4 * kActionCount + 8 + 8 + 8 * kActionCount + 8 + 1;
}  // namespace

void write_checkpoint(const std::filesystem::path& path, const std::string& identity,
                      std::uint64_t episodes_done, const JaakkolaLearner& learner) {
  ByteWriter w;
  w.put_bytes(kMagic, sizeof kMagic);
  w.put(kVersion);
  w.put_string(identity);
  w.put(episodes_done);
  w.put(learner.steps());
  w.put(learner.reward_sum());
  std::vector<std::uint32_t> keys;
  keys.reserve(learner.table().size());
  for (const auto& [o, e] : learner.table()) keys.push_back(o);
  std::sort(keys.begin(), keys.end());  // a deterministic file
  w.put(static_cast<std::uint64_t>(keys.size()));
  for (std::uint32_t o : keys) {
    const auto& e = learner.table().at(o);
    w.put(o);
    w.put(e.v);
    w.put(e.k);
    for (double q : e.q) w.put(q);
    for (std::uint64_t k : e.k_a) w.put(k);
    for (float p : e.pi) w.put(p);
    w.put(e.m);
    w.put(e.rbar_at);
    for (double m : e.m_a) w.put(m);
    w.put(e.t_pi);
    w.put(e.greedy);
  }
  w.write_with_checksum(path);
}

std::optional<std::uint64_t> read_checkpoint(const std::filesystem::path& path,
                                             const std::string& identity,
                                             JaakkolaLearner& learner) {
  if (!file_exists(path)) return std::nullopt;
  ByteReader r(path, "checkpoint", kMagic);
  if (const auto v = r.get<std::uint32_t>("the version"); v != kVersion) {
    r.fail("checkpoint version " + std::to_string(v) + ", this ecosim reads version " +
           std::to_string(kVersion) + "; pass --restart to train from scratch");
  }
  if (r.get_string("the configuration") != identity) {
    r.fail(
        "the checkpoint was made by another training configuration; remove it or pass "
        "--restart to train from scratch");
  }
  const auto episodes = r.get<std::uint64_t>("the episode count");
  const auto t = r.get<std::uint64_t>("the step count");
  const auto reward_sum = r.get<double>("the reward sum");
  const auto n = r.get<std::uint64_t>("the entry count");
  // Checked before anything is allocated for the entries: a corrupt count must not reserve
  // memory for billions of them.
  if (n != r.remaining() / kEntryBytes || r.remaining() % kEntryBytes != 0) {
    r.fail("the header announces " + std::to_string(n) + " entries, the file holds " +
           std::to_string(r.remaining()) + " bytes of entries (" + std::to_string(kEntryBytes) +
           " each)");
  }
  std::unordered_map<std::uint32_t, JaakkolaLearner::Entry> table;
  table.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto o = r.get<std::uint32_t>("an observation");
    JaakkolaLearner::Entry e;
    e.v = r.get<double>("V");
    e.k = r.get<std::uint64_t>("K");
    for (double& q : e.q) q = r.get<double>("Q");
    for (std::uint64_t& k : e.k_a) k = r.get<std::uint64_t>("K(o, a)");
    for (float& p : e.pi) p = r.get<float>("pi");
    e.m = r.get<double>("M");
    e.rbar_at = r.get<double>("the Rbar of V and Q");
    for (double& m : e.m_a) m = r.get<double>("M(o, a)");
    e.t_pi = r.get<std::uint64_t>("the policy step");
    e.greedy = r.get<std::int8_t>("the greedy action");
    if (e.greedy < -1 || e.greedy >= kActionCount) {
      r.fail("entry " + std::to_string(i) + ": greedy action " + std::to_string(e.greedy) +
             ", expected -1 (none) or an action 0.." + std::to_string(kActionCount - 1));
    }
    if (!table.emplace(o, e).second) {
      r.fail("entry " + std::to_string(i) + ": observation " + std::to_string(o) +
             " appears twice");
    }
  }
  r.expect_end();
  learner.restore(t, reward_sum, std::move(table));
  return episodes;
}

}  // namespace ecosim
