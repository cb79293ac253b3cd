#include "config/key_table.hpp"

#include <array>
#include <cstdint>
#include <filesystem>

#include "support/error_matchers.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

enum class Mode { Fast, Slow };

struct Inner {
  double gain = 0.5;
};

struct Sample {
  std::int64_t count = 3;
  int small = 7;
  double lo = 1, hi = 2;
  int cars_lo = 4, cars_hi = 4;
  std::string name = "x";
  Mode mode = Mode::Fast;
  std::filesystem::path file;
  std::array<double, 2> mix = {0.25, 0.75};
  Inner inner;
};

KeyTable<Inner> inner_keys() {
  KeyTable<Inner> t;
  t.number("deep.gain", 0, 1, ECOSIM_FIELD(gain), "a gain");
  return t;
}

KeyTable<Sample> sample_keys() {
  KeyTable<Sample> t;
  t.whole("count", 0, std::int64_t{1} << 40, ECOSIM_FIELD(count), "a count");
  t.whole("a.small", 1, 10, ECOSIM_FIELD(small), "a small whole number");
  t.range("a.span", 0, 100, ECOSIM_FIELD(lo), ECOSIM_FIELD(hi), "a range");
  t.range("a.cars", 0, 10, ECOSIM_FIELD(cars_lo), ECOSIM_FIELD(cars_hi), "cars", "cars");
  t.string("b.name", ECOSIM_FIELD(name), "a name");
  t.choice<Mode>("b.mode", {{"fast", Mode::Fast}, {"slow", Mode::Slow}}, ECOSIM_FIELD(mode),
                 "a mode");
  t.path("b.file", ECOSIM_FIELD(file), "a file");
  t.shares("mix", {"p", "q"}, ECOSIM_FIELD(mix), "shares");
  t.include(inner_keys(), ECOSIM_FIELD(inner));
  t.check([](const YamlReader& root, Sample& s) {
    if (s.hi > 50) root.child_or_empty("a").fail("span", "a range below 50", "more");
  });
  return t;
}

Sample read(const std::string& text) {
  Sample s;
  sample_keys().read(YamlReader::load_text(text, "/cfg/s.yaml"), s);
  return s;
}

TEST(KeyTable, AbsentKeysKeepTheDefaults) {
  const Sample s = read("{}");
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.small, 7);
  EXPECT_EQ(s.hi, 2);
  EXPECT_EQ(s.name, "x");
  EXPECT_EQ(s.mix[1], 0.75);
  EXPECT_EQ(s.inner.gain, 0.5);
  EXPECT_TRUE(s.file.empty());
}

TEST(KeyTable, ReadsEveryKind) {
  const Sample s = read(
      "count: 1099511627776\na: {small: 10.0, span: 5, cars: [1, 3]}\n"
      "b: {name: n, mode: slow, file: f.csv}\nmix: {p: 0.5, q: 0.5}\ndeep: {gain: 1}\n");
  EXPECT_EQ(s.count, std::int64_t{1} << 40);  // beyond a 32-bit int
  EXPECT_EQ(s.small, 10);                     // a whole number written as a decimal
  EXPECT_EQ(s.lo, 5);
  EXPECT_EQ(s.hi, 5);
  EXPECT_EQ(s.cars_hi, 3);
  EXPECT_EQ(s.mode, Mode::Slow);
  EXPECT_EQ(s.file, std::filesystem::path("/cfg/f.csv"));  // relative to the YAML file
  EXPECT_EQ(s.mix[0], 0.5);
  EXPECT_EQ(s.inner.gain, 1);
}

TEST(KeyTable, UnknownKeysAreRejectedWithTheAllowedOnesPerSection) {
  EXPECT_THROW_MSG(read("count: 1\ncuont: 2\n"), InputError,
                   HasSubstr("s.yaml:2:1: cuont: expected one of the keys count, a, b, mix, deep, "
                             "found unknown key 'cuont'"));
  EXPECT_THROW_MSG(
      read("b: {nme: n}\n"), InputError,
      HasSubstr("b.nme: expected one of the keys name, mode, file, found unknown key"));
  EXPECT_THROW_MSG(read("mix: {p: 1, r: 0}\n"), InputError,
                   HasSubstr("mix.r: expected one of the keys p, q, found unknown key 'r'"));
  EXPECT_THROW_MSG(read("a: 3\n"), InputError, HasSubstr("a: expected a map, found '3'"));
}

TEST(KeyTable, OutOfRangeValuesNameKeyRangeAndValue) {
  EXPECT_THROW_MSG(read("count: -1\n"), InputError,
                   HasSubstr("s.yaml:1:8: count: expected a whole number in [0, 1099511627776], "
                             "found -1"));
  EXPECT_THROW_MSG(read("count: 99999999999999999999\n"), InputError,
                   HasSubstr("count: expected a whole number in [0, 1099511627776], found "
                             "'99999999999999999999'"));
  EXPECT_THROW_MSG(read("a: {small: 11}\n"), InputError,
                   HasSubstr("a.small: expected a whole number in [1, 10], found 11"));
  EXPECT_THROW_MSG(read("a: {small: 2.5}\n"), InputError,
                   HasSubstr("a.small: expected a whole number in [1, 10], found '2.5'"));
  EXPECT_THROW_MSG(read("a: {span: [3, 101]}\n"), InputError,
                   HasSubstr("a.span: expected a number or a range [lo, hi] within [0, 100], "
                             "found [3, 101]"));
  EXPECT_THROW_MSG(read("a: {cars: [1, 2.5]}\n"), InputError,
                   HasSubstr("a.cars: expected whole numbers of cars, found 1, 2.5"));
  EXPECT_THROW_MSG(read("b: {name: ''}\n"), InputError,
                   HasSubstr("b.name: expected a non-empty string, found ''"));
  EXPECT_THROW_MSG(read("b: {mode: medium}\n"), InputError,
                   HasSubstr("b.mode: expected 'fast' or 'slow', found 'medium'"));
  EXPECT_THROW_MSG(read("mix: {p: 0.5}\n"), InputError,
                   HasSubstr("mix.q: expected a number, found no such key"));
  EXPECT_THROW_MSG(read("mix: {p: 0.5, q: 0.6}\n"), InputError,
                   HasSubstr("mix: expected shares that sum to 1, found 1.1"));
  EXPECT_THROW_MSG(read("deep: {gain: 2}\n"), InputError,
                   HasSubstr("deep.gain: expected a number in [0, 1], found 2"));
  EXPECT_THROW_MSG(read("a: {span: [0, 60]}\n"), InputError,
                   HasSubstr("a.span: expected a range below 50, found more"));
}

TEST(KeyTable, RequiredKeysAndTheirSectionsMustBeThere) {
  KeyTable<Sample> t;
  t.string("s.name", ECOSIM_FIELD(name), "a name").required = true;
  t.whole("s.t.count", 0, 9, ECOSIM_FIELD(count), "optional");
  Sample s;
  EXPECT_THROW_MSG(t.read(YamlReader::load_text("{}", "r.yaml"), s), InputError,
                   HasSubstr("s: expected a map, found no such key"));
  EXPECT_THROW_MSG(t.read(YamlReader::load_text("s: {t: {count: 1}}", "r.yaml"), s), InputError,
                   HasSubstr("s.name: expected a string, found no such key"));
  EXPECT_NO_THROW(t.read(YamlReader::load_text("s: {name: a}", "r.yaml"), s));
}

TEST(KeyTable, WritesEveryKeyInTableOrderAndReadsItBack) {
  Sample s = read("b: {file: f.csv}\n");
  s.count = 12;
  s.cars_lo = 2;
  s.mode = Mode::Slow;
  const std::string text = sample_keys().yaml(s);
  EXPECT_EQ(text,
            "count: 12\n"
            "a:\n  small: 7\n  span: [1, 2]\n  cars: [2, 4]\n"
            "b:\n  name: x\n  mode: slow\n  file: /cfg/f.csv\n"
            "mix:\n  p: 0.25\n  q: 0.75\n"
            "deep:\n  gain: 0.5\n");
  EXPECT_EQ(sample_keys().yaml(read(text)), text);
  EXPECT_EQ(sample_keys().yaml(Sample{}).find("file:"), std::string::npos);  // unset path
}

}  // namespace
}  // namespace ecosim
