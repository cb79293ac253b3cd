#include "sumo/scenario_files.hpp"

#include <regex>

#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {

std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& sumocfg) {
  const std::string text = read_text_file(sumocfg);
  std::vector<std::filesystem::path> out{sumocfg};
  // <net-file value="a.net.xml"/>, <route-files value="a.rou.xml,b.rou.xml"/>, ...
  static const std::regex entry(
      R"re(<(net-file|route-files|additional-files)\s+value\s*=\s*"([^"]*)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry);
       it != std::sregex_iterator(); ++it) {
    std::string list = (*it)[2];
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
        if (!std::filesystem::exists(p)) {
          throw InputError(sumocfg.string() + ": " + std::string((*it)[1]) + " '" + name +
                           "' does not exist (expected " + p.string() + ")");
        }
        out.push_back(p);
      }
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

}  // namespace ecosim
