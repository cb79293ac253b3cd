#pragma once
// Runs the ecosim command line in a child process and kills it with SIGKILL, without warning, once
// `min_episodes` episodes are stored in `db` (or after 60 s). Returns true if the child was killed
// by the signal (false if it finished first).
#include <filesystem>
#include <string>
#include <vector>

namespace ecosim::test {

bool kill_once_episodes_stored(const std::vector<std::string>& args,
                               const std::filesystem::path& db, long long min_episodes);
// Waits (up to 60 s) until `table` of the database `db`, being written by another process, holds
// at least `min_rows` rows; false if it never did.
bool wait_for_rows(const std::filesystem::path& db, const std::string& table, long long min_rows);
// Runs `args` in a child process and sends it `sig` once `table` of `db` holds `min_rows` rows
// (or after 60 s); returns the child's wait status.
int signal_once_rows_stored(const std::vector<std::string>& args, const std::filesystem::path& db,
                            const std::string& table, long long min_rows, int sig);

}  // namespace ecosim::test
