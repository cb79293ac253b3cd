#pragma once
// Every key of a campaign file (docs/evaluation.md, "The campaign file"), declared once as for the
// experiment and training files: read by load_campaign, written as the campaign's resolved YAML,
// whose text without name, episodes_per_cell, checks and record.out is the campaign's identity.
#include "config/key_table.hpp"
#include "eval/campaign.hpp"

namespace ecosim {

const KeyTable<Campaign>& campaign_keys();

}  // namespace ecosim
