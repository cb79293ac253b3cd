#include "support/scenario_builder.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "util/data_dir.hpp"

namespace ecosim::test {
namespace {

constexpr const char* kTypes = R"(<routes>
  <vType id="car" length="6" width="2" minGap="2.5" accel="5" decel="5" emergencyDecel="9" sigma="0" speedFactor="1" speedDev="0" maxSpeed="40"/>
  <vType id="ego" length="6" width="2" minGap="2.5" accel="5" decel="5" emergencyDecel="9" sigma="0" speedFactor="1" speedDev="0" maxSpeed="40"/>
</routes>
)";

constexpr const char* kConfig = R"(<configuration>
  <input><net-file value="net.net.xml"/><route-files value="vehicles.rou.xml"/></input>
</configuration>
)";

std::filesystem::path finish(const TempDir& dir, const std::string& netconvert_args) {
  dir.write("vehicles.rou.xml", kTypes);
  const auto cfg = dir.write("scenario.sumocfg", kConfig);
  const std::string cmd = "cd '" + dir.path().string() +
                          "' && SUMO_HOME=/usr/share/sumo netconvert " + netconvert_args +
                          " --no-internal-links true -o net.net.xml > netconvert.log 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("netconvert failed: " + cmd);
  return cfg;
}

}  // namespace

std::filesystem::path build_ring_scenario(const TempDir& dir, int lanes, double circumference_m) {
  const double r = circumference_m / (2 * std::numbers::pi);
  std::ostringstream nod, edg, con;
  nod << "<nodes>\n";
  edg << "<edges>\n";
  con << "<connections>\n";
  for (int k = 0; k < 4; ++k) {
    const double phi = k * std::numbers::pi / 2;
    nod << "  <node id=\"n" << k << "\" x=\"" << 200 + r * std::cos(phi) << "\" y=\""
        << 200 + r * std::sin(phi) << "\"/>\n";
    edg << "  <edge id=\"e" << k << "\" from=\"n" << k << "\" to=\"n" << (k + 1) % 4
        << "\" numLanes=\"" << lanes << "\" speed=\"40\" length=\"" << circumference_m / 4
        << "\" shape=\"";
    for (int i = 0; i <= 8; ++i) {
      const double a = phi + i * std::numbers::pi / 16;
      edg << (i ? " " : "") << 200 + r * std::cos(a) << "," << 200 + r * std::sin(a);
    }
    edg << "\"/>\n";
    for (int l = 0; l < lanes; ++l) {
      con << "  <connection from=\"e" << k << "\" to=\"e" << (k + 1) % 4 << "\" fromLane=\"" << l
          << "\" toLane=\"" << l << "\"/>\n";
    }
  }
  dir.write("ring.nod.xml", nod.str() + "</nodes>\n");
  dir.write("ring.edg.xml", edg.str() + "</edges>\n");
  dir.write("ring.con.xml", con.str() + "</connections>\n");
  return finish(dir, "-n ring.nod.xml -e ring.edg.xml -x ring.con.xml --no-turnarounds true");
}

std::filesystem::path build_straight_scenario(const TempDir& dir, int lanes) {
  dir.write("road.nod.xml",
            "<nodes><node id=\"a\" x=\"0\" y=\"0\"/><node id=\"b\" x=\"2000\" y=\"0\"/></nodes>\n");
  dir.write("road.edg.xml", "<edges><edge id=\"hw\" from=\"a\" to=\"b\" numLanes=\"" +
                                std::to_string(lanes) + "\" speed=\"40\"/></edges>\n");
  return finish(dir, "-n road.nod.xml -e road.edg.xml");
}

std::filesystem::path level0_experiment() {
  return data_dir().parent_path() / "tests/data/level0-experiment.yaml";
}

std::filesystem::path shipped_scenario() {
  return data_dir().parent_path() / "sumo_scenarios/highway3/scenario.sumocfg";
}

}  // namespace ecosim::test
