#pragma once
// Building lookup tables from CSV files. Errors name the file and the row.
#include <filesystem>
#include <string>

#include "powertrain/lookup_table.hpp"
#include "util/csv_table.hpp"

namespace ecosim {

// A 1-D table from two columns of a CSV file.
Table1D table1d_from_csv(const CsvTable& csv, const std::string& x_column,
                         const std::string& y_column);

// A 2-D table from a CSV file in long format: one row per grid point, sorted by x then y, e.g.
//   speed_rpm,torque_nm,efficiency
//   0,-320,0.84
//   0,-300,0.84   ...
// Every x must carry the same, strictly increasing y values (a full grid).
Table2D table2d_from_csv(const CsvTable& csv, const std::string& x_column,
                         const std::string& y_column, const std::string& value_column);

}  // namespace ecosim
