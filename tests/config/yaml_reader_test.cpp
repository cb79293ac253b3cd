#include "config/yaml_reader.hpp"

#include "support/error_matchers.hpp"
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

}  // namespace
}  // namespace ecosim
