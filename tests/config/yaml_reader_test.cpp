#include "config/yaml_reader.hpp"

#include <chrono>

#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

YamlReader load(const std::string& text) { return YamlReader::load_text(text, "c.yaml"); }

TEST(YamlReader, ReadsTypedValues) {
  const auto y = load("a: 1.5\nb: 3\nc: hello\nm:\n  x: 2\n");
  EXPECT_EQ(y.number("a"), 1.5);
  EXPECT_EQ(y.positive_integer("b"), 3);
  EXPECT_EQ(y.string("c"), "hello");
  EXPECT_EQ(y.child("m").number("x"), 2);
  EXPECT_EQ(y.number_or("missing", 7), 7);
}

TEST(YamlReader, SyntaxErrorGivesFileLineColumn) {
  EXPECT_THROW_MSG(load("a: 1\nb: [1, 2\n"), InputError,
                   HasSubstr("c.yaml:3:1: expected valid YAML, found a syntax error"));
}

TEST(YamlReader, WrongTypeGivesFileLineColumnKeyExpectedFound) {
  const auto y = load("a: 1\nm:\n  x: fast\n  s: [1, 2]\n");
  EXPECT_THROW_MSG(y.child("m").number("x"), InputError,
                   HasSubstr("c.yaml:3:6: m.x: expected a finite number, found 'fast'"));
  EXPECT_THROW_MSG(y.child("m").number("s"), InputError,
                   HasSubstr("c.yaml:4:6: m.s: expected a finite number, found a sequence"));
  EXPECT_THROW_MSG(y.child("a"), InputError, HasSubstr("c.yaml:1:4: a: expected a map, found '1'"));
  EXPECT_THROW_MSG(y.child("m").positive_integer("x"), InputError,
                   HasSubstr("m.x: expected a positive integer, found 'fast'"));
}

TEST(YamlReader, RangeChecksSayWhatWasExpected) {
  const auto y = load("a: -2\nb: .inf\n");
  EXPECT_THROW_MSG(y.positive_number("a"), InputError,
                   HasSubstr("c.yaml:1:4: a: expected a number > 0, found -2"));
  EXPECT_THROW_MSG(y.number_in("a", 0, 1), InputError,
                   HasSubstr("a: expected a number in [0, 1], found -2"));
  EXPECT_THROW_MSG(y.number("b"), InputError,
                   HasSubstr("b: expected a finite number, found '.inf'"));
}

TEST(YamlReader, MissingKeyNamesTheMapAndTheKey) {
  const auto y = load("m:\n  x: 1\n");
  EXPECT_THROW_MSG(y.child("m").number("y"), InputError,
                   HasSubstr("c.yaml:2:3: m.y: expected a number, found no such key"));
}

TEST(YamlReader, UnknownKeysAreRejectedAtTheirPosition) {
  const auto y = load("a: 1\nm:\n  x: 1\n  typo: 2\n");
  EXPECT_NO_THROW(y.expect_keys({"a", "m"}));
  EXPECT_THROW_MSG(
      y.child("m").expect_keys({"x", "y"}), InputError,
      HasSubstr("c.yaml:4:3: m.typo: expected one of the keys x, y, found unknown key 'typo'"));
}

TEST(YamlReader, TopLevelMustBeAMap) {
  EXPECT_THROW_MSG(
      load("- 1\n- 2\n"), InputError,
      HasSubstr("c.yaml:1:1: expected a map of settings at the top level, found a sequence"));
}

// --set: a setting from the command line replaces the file's value or adds a key, a whole section
// included; errors about it name the setting, not a line of the file; the file's other keys keep
// their lines.
TEST(YamlReader, SettingsFromTheCommandLineReplaceOrAddKeys) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", "seed: 1\nm:\n  x: 2\n  y: 3\n");
  const auto y = YamlReader::load_file(
      file, {"seed=7", "m.x=5", "m.z={a: 1}", "n.deep.k=hello", "path=sub/f.txt"});
  EXPECT_EQ(y.number("seed"), 7);
  EXPECT_EQ(y.child("m").number("x"), 5);
  EXPECT_EQ(y.child("m").number("y"), 3);
  EXPECT_EQ(y.child("m").child("z").number("a"), 1);
  EXPECT_EQ(y.child("n").child("deep").string("k"), "hello");
  EXPECT_EQ(y.file_path("path"), dir.path() / "sub/f.txt");  // relative to the file

  const auto bad = YamlReader::load_file(file, {"m.x=fast", "new.k=1"});
  EXPECT_THROW_MSG(bad.child("m").number("x"), InputError,
                   HasSubstr("--set m.x=fast: m.x: expected a finite number, found 'fast'"));
  EXPECT_THROW_MSG(bad.child("m").number_in("y", 5, 9), InputError, HasSubstr("c.yaml:4:6: m.y"));
  EXPECT_THROW_MSG(bad.expect_keys({"seed", "m"}), InputError,
                   HasSubstr("--set new.k=1: new: expected one of the keys seed, m"));
  EXPECT_THROW_MSG(YamlReader::load_file(file, {"seed"}), InputError,
                   HasSubstr("--set seed: expected KEY=VALUE"));
  EXPECT_THROW_MSG(YamlReader::load_file(file, {"m..x=1"}), InputError,
                   HasSubstr("--set m..x=1: expected KEY=VALUE"));
  EXPECT_THROW_MSG(YamlReader::load_file(file, {"seed=[1"}), InputError,
                   HasSubstr("--set seed=[1: expected a YAML value, found a syntax error"));
}

// Issue 33 D: nested aliases (the "billion laughs" shape) stood for 10^8 values and stalled every
// reader for minutes. Ten levels of ten now stop at the first walk, at once, and say why.
std::string alias_bomb(int levels) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= levels; ++i) {
    const std::string me = "a" + std::to_string(i), below = "*a" + std::to_string(i - 1);
    text += me + ": &" + me + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + below;
    text += "]\n";
  }
  return text;
}

TEST(YamlReader, AliasesThatExpandBeyondABoundAreRefusedAtOnce) {
  const auto started = std::chrono::steady_clock::now();
  EXPECT_THROW_MSG(YamlReader::load_text(alias_bomb(10), "bomb.yaml"), InputError,
                   HasSubstr("bomb.yaml:1:"));
  EXPECT_THROW_MSG(YamlReader::load_text(alias_bomb(10), "bomb.yaml"), InputError,
                   HasSubstr("expected at most 100000 values, found more once its aliases are "
                             "followed"));
  // Within a second, where the bomb took 18 s at 8 levels before (a generous bound, not a timing
  // target: the bound stops the walk after 10^5 values).
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(10));
  // A few aliases within the bound are still read.
  const auto y = YamlReader::load_text("base: &b {x: 1}\ncopy: *b\n", "ok.yaml");
  EXPECT_EQ(y.child("copy").number("x"), 1);
}

// Issue 33 E: the same key twice in a --set value was accepted (the first won).
TEST(YamlReader, ASetValueWithAKeyTwiceIsRefusedLikeAFile) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", "seed: 1\ntraffic: {cars: 3}\n");
  EXPECT_THROW_MSG(YamlReader::load_file(file, {"traffic={cars: 5, cars: 6}"}), InputError,
                   HasSubstr("--set traffic={cars: 5, cars: 6}:1:11: traffic.cars: expected each "
                             "key once, found it again"));
  EXPECT_THROW_MSG(YamlReader::load_file(file, {"seed=" + alias_bomb(6)}), InputError,
                   HasSubstr("expected at most 100000 values"));
}

// Issue 33 O: "010" is ten, as `--seed 010` and YAML 1.2 read it (yaml-cpp read it as octal 8).
TEST(YamlReader, WholeNumbersAreDecimal) {
  const auto y = YamlReader::load_text("a: 010\nb: 0x10\nc: 25.0\n", "w.yaml");
  EXPECT_EQ(y.whole_number_in("a", 0, 100), 10);
  EXPECT_EQ(y.positive_integer("a"), 10);
  EXPECT_THROW_MSG(y.whole_number_in("b", 0, 100), InputError,
                   HasSubstr("b: expected a whole number in [0, 100], found '0x10'"));
  EXPECT_EQ(y.whole_number_in("c", 0, 100), 25);  // decimals that are whole, as before
}

// Issue 33 O: a check of a whole section that a --set changed part of names the setting too.
TEST(YamlReader, ASectionChangedByASetNamesTheSet) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", "seed: 1\nm: {a: 1, b: 2}\n");
  const auto y = YamlReader::load_file(file, {"m.a=5"});
  EXPECT_THROW_MSG(y.fail("m", "shares that sum to 1", "7"), InputError,
                   HasSubstr("c.yaml:2:4 with --set m.a=5: m: expected shares that sum to 1"));
}

}  // namespace
}  // namespace ecosim
