#include "policy/policy_file.hpp"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {

constexpr char kMagic[8] = {'E', 'C', 'O', 'S', 'I', 'M', 'P', 'L'};

class Writer {
 public:
  template <typename T>
  void put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // x86-64 and every target we build for is little-endian
    out.append(b, sizeof(T));
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    out += s;
  }
  std::string out;
};

class Reader {
 public:
  Reader(const std::string& data, std::string file) : d_(data), file_(std::move(file)) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, d_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint32_t>(what);
    need(n, what);
    std::string s = d_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::size_t pos() const { return pos_; }

 private:
  void need(std::size_t n, const char* what) const {
    if (d_.size() - pos_ < n) {
      throw InputError(file_ + ": truncated policy file: expected " + what + " at byte " +
                       std::to_string(pos_) + ", found the end of the file (" +
                       std::to_string(d_.size()) + " bytes)");
    }
  }
  const std::string& d_;
  std::string file_;
  std::size_t pos_ = 0;
};

std::uint32_t crc(const char* p, std::size_t n) {
  return static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(p), static_cast<uInt>(n)));
}

std::uint32_t space_size(std::uint32_t observations) {
  std::uint32_t n = 1;
  for (std::uint32_t i = 0; i < observations; ++i) n *= 3;
  return n;
}

}  // namespace

void write_policy_file(const std::filesystem::path& path, const PolicyFileContents& c) {
  Writer w;
  w.out.append(kMagic, sizeof kMagic);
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
  w.put(crc(w.out.data(), w.out.size()));
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(w.out.data(), static_cast<std::streamsize>(w.out.size()));
    if (!f) throw Error(tmp + ": cannot write the policy file");
  }
  std::filesystem::rename(tmp, path);
}

PolicyFileContents read_policy_file(const std::filesystem::path& path) {
  const std::string data = read_text_file(path);
  const std::string f = path.string();
  if (data.size() < sizeof kMagic || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) {
    throw InputError(f + ": not an ecosim policy file (expected the magic bytes ECOSIMPL)");
  }
  Reader r(data, f);
  r.get<std::uint64_t>("the magic bytes");
  PolicyFileContents c;
  auto& h = c.header;
  h.format_version = r.get<std::uint32_t>("the format version");
  if (h.format_version != kPolicyFormatVersion) {
    throw InputError(f + ": policy format version " + std::to_string(h.format_version) +
                     ", expected " + std::to_string(kPolicyFormatVersion));
  }
  h.observations = r.get<std::uint32_t>("the observation count");
  h.actions = r.get<std::uint32_t>("the action count");
  if (h.observations != kLevelKObservations && h.observations != kAvObservations) {
    throw InputError(f + ": observation space of " + std::to_string(h.observations) +
                     " observations, expected 11 or 13");
  }
  if (h.actions != static_cast<std::uint32_t>(kActionCount)) {
    throw InputError(f + ": " + std::to_string(h.actions) + " actions, expected 7");
  }
  h.min_visits = r.get<std::uint32_t>("min_visits");
  h.seed = r.get<std::uint64_t>("the seed");
  h.episodes = r.get<std::uint64_t>("the episode count");
  const auto n = r.get<std::uint64_t>("the state count");
  h.name = r.get_string("the name");
  h.ecosim_revision = r.get_string("the ecosim revision");
  h.training_config = r.get_string("the training configuration");
  const std::size_t record = 4 + 8 + 4 * kActionCount;
  if (n > (data.size() - r.pos()) / record) {
    throw InputError(f + ": truncated policy file: the header announces " + std::to_string(n) +
                     " states, the file holds at most " +
                     std::to_string((data.size() - r.pos()) / record));
  }
  const std::uint32_t space = space_size(h.observations);
  c.states.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    PolicyFileState s{};
    s.observation = r.get<std::uint32_t>("a state");
    s.visits = r.get<std::uint64_t>("a visit count");
    for (float& p : s.pi) p = r.get<float>("a probability");
    if (s.observation >= space) {
      throw InputError(f + ": state " + std::to_string(i) + " has observation index " +
                       std::to_string(s.observation) + ", outside the space of 3^" +
                       std::to_string(h.observations));
    }
    c.states.push_back(s);
  }
  const std::size_t body = r.pos();
  const auto stored = r.get<std::uint32_t>("the checksum");
  if (stored != crc(data.data(), body)) {
    throw InputError(f + ": checksum mismatch: the file is corrupt");
  }
  if (r.pos() != data.size()) {
    throw InputError(f + ": " + std::to_string(data.size() - r.pos()) +
                     " unexpected bytes after the checksum");
  }
  for (const auto& s : c.states) {
    double total = 0;
    for (float p : s.pi) {
      if (!(p >= 0) || !std::isfinite(p)) {
        throw InputError(f + ": observation " + std::to_string(s.observation) +
                         ": expected probabilities >= 0");
      }
      total += p;
    }
    if (std::abs(total - 1.0) > 1e-3) {
      throw InputError(f + ": observation " + std::to_string(s.observation) +
                       ": probabilities sum to " + std::to_string(total) + ", expected 1");
    }
  }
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
