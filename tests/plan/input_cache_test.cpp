// The plan layer's file cache: each file read once, the same loaded policy shared, the same plans
// as without it.
#include "plan/input_cache.hpp"

#include <gtest/gtest.h>

#include "experiment/policy_factory.hpp"
#include "policy/policy_file.hpp"
#include "support/sample_policy.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

PolicyFileContents table(float p) {
  return test::sample_policy({{7, 25, {p, 1.0f - p, 0, 0, 0, 0, 0}}});
}

// A policy file is loaded once: the second request gets the same object and the same provenance
// even after the file changed on disk (every plan of a command sees one content).
TEST(InputCache, LoadsAPolicyFileOnce) {
  test::TempDir dir;
  const auto file = dir.path() / "a.policy";
  write_policy_file(file, table(0.5f));
  InputCache cache;
  const auto first = cache.policy(file.string(), 11, "test");
  const InputFile first_input = cache.policy_input("policy:level1", file);
  write_policy_file(file, table(0.25f));
  EXPECT_EQ(cache.policy(file.string(), 11, "test"), first);
  const InputFile again = cache.policy_input("policy:level2", file);
  EXPECT_EQ(again.content, first_input.content);
  EXPECT_EQ(again.role, "policy:level2");  // the role is the caller's
  EXPECT_NE(policy_input("policy:level1", file).content, first_input.content);  // file did change
}

TEST(InputCache, MakesBuiltInPoliciesAnew) {
  InputCache cache;
  EXPECT_NE(cache.policy("random", 0, "test"), cache.policy("random", 0, "test"));
}

// A file that is missing is an error each time it is asked for, not a cached absence.
TEST(InputCache, RemembersNoFailure) {
  test::TempDir dir;
  const auto file = dir.path() / "late.policy";
  InputCache cache;
  EXPECT_THROW(cache.policy(file.string(), 11, "x.yaml: ego.policy"), InputError);
  EXPECT_THROW(cache.text(dir.path() / "late.yaml"), Error);
  write_policy_file(file, table(0.5f));
  dir.write("late.yaml", "a: 1\n");
  EXPECT_NE(cache.policy(file.string(), 11, "x.yaml: ego.policy"), nullptr);
  EXPECT_EQ(cache.text(dir.path() / "late.yaml"), "a: 1\n");
}

}  // namespace
}  // namespace ecosim
