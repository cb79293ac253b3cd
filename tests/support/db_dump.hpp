#pragma once
// Table contents for comparisons: every row of a table ordered by its primary key, every column
// but run_id, REAL values by their exact bits.
#include <filesystem>
#include <string>

namespace ecosim::test {

std::string dump_table(const std::filesystem::path& db, const std::string& table,
                       const std::string& order_by);
long long count_rows(const std::filesystem::path& db, const std::string& sql);

}  // namespace ecosim::test
