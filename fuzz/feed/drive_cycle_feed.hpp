#pragma once
// Feeds bytes to the drive cycle reader (src/powertrain/drive_cycle: the CSV of read_drive_cycle,
// parsed and checked by drive_cycle_from_csv). Shared by fuzz/drive_cycle_fuzz.cpp and the
// regression test.
#include <string>
#include <string_view>

#include "powertrain/drive_cycle.hpp"
#include "util/csv_table.hpp"
#include "util/errors.hpp"

namespace ecosim::fuzz {

// True if the reader accepted the input; ecosim::Error is a rejection, anything else a finding.
inline bool feed_drive_cycle(std::string_view bytes) {
  try {
    const DriveCycle c =
        drive_cycle_from_csv(CsvTable::parse(std::string(bytes), "fuzz.csv"), "fuzz");
    (void)c.duration_s();
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace ecosim::fuzz
