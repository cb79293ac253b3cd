#pragma once
// `ecosim merge`: the databases of the shards of one `run` or `eval` command (`--shard I/N` on
// several machines) joined into one, with the same tables as one process would have written.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace ecosim {

struct MergeSummary {
  std::int64_t runs_added = 0, runs_continued = 0;
  std::int64_t episodes = 0;
  std::int64_t campaigns = 0;
};

// Checks every input first (results schema, only `run` and `eval` runs, the same run identities
// and campaigns in every input, no episode in two inputs or already in `out`), then copies them
// into `out` (created if missing) in one transaction: on any error `out` is left as it was.
// Throws InputError naming the file and what differs.
MergeSummary merge_results(const std::filesystem::path& out,
                           const std::vector<std::filesystem::path>& inputs);

}  // namespace ecosim
