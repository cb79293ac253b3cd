// Policies by name, and a policy file as a run's input.
#include "experiment/policy_factory.hpp"

#include <gtest/gtest.h>

#include "policy/policy_file.hpp"
#include "support/sample_policy.hpp"
#include "support/temp_dir.hpp"

namespace ecosim {
namespace {

PolicyFileContents table(float p) {
  return test::sample_policy({{7, 25, {p, 1.0f - p, 0, 0, 0, 0, 0}}});
}

// Two files of the same size and header that differ in one probability are different inputs
// (the identity of a run that reads them differs); the CRC is the file's own check value.
TEST(PolicyInput, DependsOnTheTableNotOnlyOnSizeAndHeader) {
  test::TempDir dir;
  write_policy_file(dir.path() / "a.policy", table(0.5f));
  write_policy_file(dir.path() / "b.policy", table(0.25f));
  const InputFile a = policy_input("policy:ego", dir.path() / "a.policy");
  const InputFile b = policy_input("policy:ego", dir.path() / "b.policy");
  EXPECT_NE(a.content, b.content);
  EXPECT_EQ(a.content.find("crc32 2144df1c"), std::string::npos) << a.content;
  EXPECT_EQ(a.content.substr(a.content.find(','), std::string::npos),
            b.content.substr(b.content.find(','), std::string::npos));  // size and header alike
}

}  // namespace
}  // namespace ecosim
