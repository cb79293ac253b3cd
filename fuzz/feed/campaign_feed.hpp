#pragma once
// Feeds bytes to the campaign reader (src/eval/campaign load_campaign), which also reads the
// experiment file it names or the one beside its scenario; no SUMO runs. The input is a file set
// (fuzz/feed/file_set.hpp): campaign.yaml, then e.g. "#@file experiment.yaml" and its text.
// Shared by fuzz/campaign_fuzz.cpp and the regression test.
#include <string_view>

#include "eval/campaign.hpp"
#include "fuzz/feed/file_set.hpp"
#include "util/errors.hpp"

namespace ecosim::fuzz {

// True if the reader accepted the input; ecosim::Error is a rejection, anything else a finding.
inline bool feed_campaign(std::string_view bytes) {
  const auto path = write_file_set(bytes, "campaign.yaml");
  if (path.empty()) return false;
  try {
    const Campaign c = load_campaign(path);
    (void)campaign_key(c);
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace ecosim::fuzz
