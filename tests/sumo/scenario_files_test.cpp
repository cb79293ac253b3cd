// The files of a SUMO scenario, read from the .sumocfg as XML (issue 19 C: a pattern missed a
// single-quoted attribute and SUMO's synonyms, so the network was left out of a run's identity).
#include "sumo/scenario_files.hpp"

#include "support/error_matchers.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::HasSubstr;

std::vector<std::filesystem::path> files_of(const test::TempDir& dir, const std::string& body) {
  for (const char* f : {"a.net.xml", "b.rou.xml", "c.rou.xml", "d.add.xml"}) dir.write(f, "<x/>");
  return scenario_files(dir.write("s.sumocfg", "<configuration>" + body + "</configuration>"));
}

TEST(ScenarioFiles, EveryQuotingAndSynonymNamesTheFiles) {
  test::TempDir dir;
  const auto d = dir.path();
  using V = std::vector<std::filesystem::path>;
  EXPECT_EQ(files_of(dir, "<input><net-file value=\"a.net.xml\"/></input>"),
            (V{d / "s.sumocfg", d / "a.net.xml"}));
  EXPECT_EQ(files_of(dir, "<input><net-file value='a.net.xml'/></input>"),
            (V{d / "s.sumocfg", d / "a.net.xml"}));
  EXPECT_EQ(
      files_of(dir,
               "<input><net value='a.net.xml'/><routes value=' b.rou.xml, c.rou.xml'/>"
               "</input><a value=\"d.add.xml\"/>"),
      (V{d / "s.sumocfg", d / "a.net.xml", d / "b.rou.xml", d / "c.rou.xml", d / "d.add.xml"}));
  EXPECT_EQ(files_of(dir,
                     "<input><n value=\"a.net.xml\"/><r value=\"b.rou.xml\"/></input>"
                     "<time><step-length value=\"1\"/></time>"),
            (V{d / "s.sumocfg", d / "a.net.xml", d / "b.rou.xml"}));
}

TEST(ScenarioFiles, AMissingFileOrNotXmlIsNamed) {
  test::TempDir dir;
  EXPECT_THROW_MSG(files_of(dir, "<input><net value='nosuch.net.xml'/></input>"), InputError,
                   HasSubstr("s.sumocfg: net-file 'nosuch.net.xml' does not exist"));
  EXPECT_THROW_MSG(scenario_files(dir.write("t.sumocfg", "not XML")), InputError,
                   HasSubstr("t.sumocfg: expected a SUMO configuration (XML), found"));
}

}  // namespace
}  // namespace ecosim
