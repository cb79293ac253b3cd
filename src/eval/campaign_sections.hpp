#pragma once
// The campaign file's structured keys (cars, policies, environments, cells, checks): how each is
// read, with every error naming the file, line and key, and written back into the campaign's
// resolved YAML. The key table of campaign_keys.cpp calls these; a key's reader may use what
// the keys before it in the table have read.
#include <yaml-cpp/yaml.h>

#include <string_view>

#include "config/yaml_reader.hpp"
#include "eval/campaign.hpp"

namespace ecosim {

// `section` is the reader of the map holding the key, `key` its name there.
void read_campaign_cars(const YamlReader& section, std::string_view key, Campaign& c);
void read_campaign_policies(const YamlReader& section, std::string_view key, Campaign& c);
void read_campaign_environments(const YamlReader& section, std::string_view key, Campaign& c);
// Needs the policies, environments and densities.
void read_campaign_cells(const YamlReader& section, std::string_view key, Campaign& c);
// Needs the cells.
void read_campaign_checks(const YamlReader& section, std::string_view key, Campaign& c);

void write_campaign_cars(YAML::Emitter& e, const Campaign& c);
void write_campaign_policies(YAML::Emitter& e, const Campaign& c);
void write_campaign_environments(YAML::Emitter& e, const Campaign& c);
// As {policies: [p], environments: [e]} per pair in run order: read again, the same cells.
void write_campaign_cells(YAML::Emitter& e, const Campaign& c);
void write_campaign_checks(YAML::Emitter& e, const Campaign& c);

}  // namespace ecosim
