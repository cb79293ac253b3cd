#pragma once
// The files a SUMO scenario is made of: the .sumocfg and the net, route and additional files it
// names (paths relative to the .sumocfg). Recorded with every run so that it can be replayed.
#include <filesystem>
#include <vector>

namespace ecosim {

// The .sumocfg first. Throws InputError naming the .sumocfg if it or a file it names is missing.
std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& sumocfg);

}  // namespace ecosim
