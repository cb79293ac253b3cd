#pragma once
// Episodes on several processes of this machine: each worker is a fork with its own simulator
// (libsumo holds one simulation per process) and its own database connection.
#include <functional>
#include <vector>

namespace ecosim {

// Splits `todo` over `workers` processes (item j to worker j mod workers) and runs `work` on each
// share in its process; each worker reports how many items it has done through `report`, and the
// parent, about every 250 ms until all have exited, tells `progress` the sum (kept in memory the
// processes share, so that the parent need not count stored rows). Returns false if a worker
// failed (its error is printed on stderr, naming the worker).
bool run_in_workers(int workers, const std::vector<int>& todo,
                    const std::function<void(const std::vector<int>& share,
                                             const std::function<void(int done)>& report)>& work,
                    const std::function<void(int done)>& progress);

}  // namespace ecosim
