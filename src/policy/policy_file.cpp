#include "policy/policy_file.hpp"

#include <cmath>
#include <unordered_map>

#include "util/binary_io.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

constexpr char kMagic[8] = {'E', 'C', 'O', 'S', 'I', 'M', 'P', 'L'};
constexpr std::size_t kStateBytes = 4 + 8 + 4 * kActionCount;

std::uint32_t space_size(std::uint32_t observations) {
  std::uint32_t n = 1;
  for (std::uint32_t i = 0; i < observations; ++i) n *= 3;
  return n;
}

}  // namespace

void write_policy_file(const std::filesystem::path& path, const PolicyFileContents& c) {
  ByteWriter w;
  w.put_bytes(kMagic, sizeof kMagic);
  w.put(kPolicyFormatVersion);
  w.put(c.header.observations);
  w.put(c.header.actions);
  w.put(c.header.min_visits);
  w.put(c.header.seed);
  w.put(c.header.episodes);
  w.put(static_cast<std::uint64_t>(c.states.size()));
  w.put_string(c.header.name);
  w.put_string(c.header.ecosim_revision);
  w.put_string(c.header.training_config);
  for (const auto& s : c.states) {
    w.put(s.observation);
    w.put(s.visits);
    for (float p : s.pi) w.put(p);
  }
  w.write_with_checksum(path);
}

PolicyFileContents read_policy_file(const std::filesystem::path& path) {
  ByteReader r(path, "policy file", kMagic);
  PolicyFileContents c;
  auto& h = c.header;
  h.format_version = r.get<std::uint32_t>("the format version");
  if (h.format_version != kPolicyFormatVersion) {
    r.fail("policy format version " + std::to_string(h.format_version) + ", expected " +
           std::to_string(kPolicyFormatVersion));
  }
  h.observations = r.get<std::uint32_t>("the observation count");
  h.actions = r.get<std::uint32_t>("the action count");
  if (h.observations != kLevelKObservations && h.observations != kAvObservations) {
    r.fail("an observation space of " + std::to_string(h.observations) +
           " observations, expected 11 or 13");
  }
  if (h.actions != static_cast<std::uint32_t>(kActionCount)) {
    r.fail(std::to_string(h.actions) + " actions, expected 7");
  }
  h.min_visits = r.get<std::uint32_t>("min_visits");
  h.seed = r.get<std::uint64_t>("the seed");
  h.episodes = r.get<std::uint64_t>("the episode count");
  const auto n = r.get<std::uint64_t>("the state count");
  h.name = r.get_string("the name");
  h.ecosim_revision = r.get_string("the ecosim revision");
  h.training_config = r.get_string("the training configuration");
  if (n != r.remaining() / kStateBytes || r.remaining() % kStateBytes != 0) {
    r.fail("the header announces " + std::to_string(n) + " states, the file holds " +
           std::to_string(r.remaining()) + " bytes of states (" + std::to_string(kStateBytes) +
           " each)");
  }
  const std::uint32_t space = space_size(h.observations);
  c.states.reserve(n);
  // Each observation once (issue 19: a repeated index was accepted, the last row winning).
  std::unordered_map<std::uint32_t, std::uint64_t> first_state;
  first_state.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    PolicyFileState s{};
    s.observation = r.get<std::uint32_t>("a state");
    s.visits = r.get<std::uint64_t>("a visit count");
    double total = 0;
    for (float& p : s.pi) {
      p = r.get<float>("a probability");
      if (!(p >= 0) || !std::isfinite(p))
        r.fail("state " + std::to_string(i) + ": a negative probability");
      total += p;
    }
    if (s.observation >= space) {
      r.fail("state " + std::to_string(i) + " has observation index " +
             std::to_string(s.observation) + ", outside the space of 3^" +
             std::to_string(h.observations));
    }
    if (std::abs(total - 1.0) > 1e-3) {
      r.fail("observation " + std::to_string(s.observation) + ": probabilities sum to " +
             std::to_string(total) + ", expected 1");
    }
    if (const auto [at, fresh] = first_state.emplace(s.observation, i); !fresh) {
      r.fail("state " + std::to_string(i) + " repeats observation index " +
             std::to_string(s.observation) + " (first at state " + std::to_string(at->second) +
             "), expected each observation once");
    }
    c.states.push_back(s);
  }
  r.expect_end();
  return c;
}

std::shared_ptr<const TabularPolicy> load_policy(const std::filesystem::path& path,
                                                 int expected_observations,
                                                 std::shared_ptr<const Policy> fallback) {
  const PolicyFileContents c = read_policy_file(path);
  if (expected_observations != 0 &&
      c.header.observations != static_cast<std::uint32_t>(expected_observations)) {
    throw InputError(path.string() + ": a policy over " + std::to_string(c.header.observations) +
                     " observations, expected " + std::to_string(expected_observations));
  }
  auto p = std::make_shared<TabularPolicy>(c.header.name, static_cast<int>(c.header.observations),
                                           std::move(fallback));
  for (const auto& s : c.states) p->set_row(s.observation, s.pi);
  return p;
}

}  // namespace ecosim
