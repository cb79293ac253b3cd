#include "sumo/scenario_files.hpp"

#include <array>
#include <pugixml.hpp>
#include <string_view>

#include "util/errors.hpp"
#include "util/file_kind.hpp"

namespace ecosim {
namespace {

// The SUMO options that load input files, with their synonyms as SUMO 1.15 accepts them in a
// configuration file (`sumo --help`): every file SUMO would load belongs to a run's identity.
struct FileOption {
  std::string_view name;
  std::array<std::string_view, 2> synonyms;
};
constexpr std::array<FileOption, 3> kFileOptions = {{{"net-file", {"n", "net"}},
                                                     {"route-files", {"r", "routes"}},
                                                     {"additional-files", {"a", "additional"}}}};

const FileOption* file_option(std::string_view element) {
  for (const FileOption& o : kFileOptions) {
    if (element == o.name || element == o.synonyms[0] || element == o.synonyms[1]) return &o;
  }
  return nullptr;
}

}  // namespace

std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& sumocfg) {
  require_regular_if_exists(sumocfg, "a SUMO configuration");
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(sumocfg.c_str());
  if (!parsed) {
    throw InputError(
        sumocfg.string() + ": expected a SUMO configuration (XML), found " +
        (parsed.status == pugi::status_file_not_found
             ? std::string("no such file")
             : std::string(parsed.description()) + " at byte " + std::to_string(parsed.offset)));
  }
  std::vector<std::filesystem::path> out{sumocfg};
  // <net-file value="a.net.xml"/>, <route-files value='a.rou.xml,b.rou.xml'/>, <n value=.../>,
  // in any section of the configuration, quoted either way: an XML parser, as SUMO has.
  for (const pugi::xpath_node& x : doc.select_nodes("/*//*[@value]")) {
    const pugi::xml_node node = x.node();
    const FileOption* option = file_option(node.name());
    if (option == nullptr) continue;
    const std::string list = node.attribute("value").value();
    std::size_t start = 0;
    while (start <= list.size()) {
      const auto comma = list.find(',', start);
      std::string name =
          list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      name.erase(0, name.find_first_not_of(' '));
      name.erase(name.find_last_not_of(' ') + 1);
      if (!name.empty()) {
        const std::filesystem::path p = std::filesystem::path(name).is_absolute()
                                            ? std::filesystem::path(name)
                                            : sumocfg.parent_path() / name;
        if (!file_exists(p)) {
          throw InputError(sumocfg.string() + ": " + std::string(option->name) + " '" + name +
                           "' does not exist (expected " + p.string() + ")");
        }
        require_regular_if_exists(p, std::string(option->name) + " of " + sumocfg.string());
        out.push_back(p);
      }
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

}  // namespace ecosim
