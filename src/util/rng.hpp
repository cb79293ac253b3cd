#pragma once
// The one random-number generator of ecosim: mt19937_64, whose output sequence the C++ standard
// fixes, with our own conversions to doubles and integers (the standard distributions are
// implementation-defined), so that a seed gives the same numbers with any standard library.
#include <cstdint>
#include <random>

namespace ecosim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  // The generator of stream `stream` (e.g. episode k) of a run with seed `seed`: independent of
  // the order in which streams are used or the process that uses them.
  static Rng for_stream(std::uint64_t seed, std::uint64_t stream);

  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // An integer in [0, n), n > 0; the modulo bias is below n / 2^64, far below anything measured.
  std::uint64_t below(std::uint64_t n) { return gen_() % n; }
  std::uint64_t next() { return gen_(); }

 private:
  std::mt19937_64 gen_;
};

}  // namespace ecosim
