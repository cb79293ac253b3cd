#pragma once
// One spelling per file: absolute, with `.`, `..` and symbolic links resolved as far as the path
// exists. Paths that enter a run's identity (the scenario, the vehicle, policy files) go through
// it, so that `ecosim run X/s.sumocfg`, `cd X && ecosim run s.sumocfg` and the absolute path are
// one run, not three.
#include <filesystem>

namespace ecosim {

std::filesystem::path canonical_path(const std::filesystem::path& p);

}  // namespace ecosim
