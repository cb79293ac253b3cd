#pragma once
// The views of the results database (docs/results-schema.md). They hold no data:
// ensure_results_schema makes them anew whenever the text stored in a database differs from these
// definitions.
#include <string>
#include <vector>

namespace ecosim {

struct ResultsView {
  std::string name;
  std::string sql;  // CREATE VIEW <name> AS ..., as sqlite_master stores it
};

// In the order they can be made (a view after those it reads).
const std::vector<ResultsView>& results_views();

}  // namespace ecosim
