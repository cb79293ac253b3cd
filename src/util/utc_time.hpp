#pragma once
#include <string>

namespace ecosim {
// Current time as ISO 8601 UTC with milliseconds, e.g. "2026-12-12T05:38:24.123Z".
std::string utc_now_iso8601();
}  // namespace ecosim
