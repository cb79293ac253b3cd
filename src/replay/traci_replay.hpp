#pragma once
// Plays a stored episode in sumo-gui (or, headless, in plain sumo) started as a subprocess and
// driven through libtraci: every vehicle is put at its stored x, y and angle each step
// (moveToXY with keepRoute 2), vehicles are coloured by driver level, and the view follows the ego.
#include <filesystem>

#include "results/stored_episode.hpp"
#include "traffic/sumo_scenario.hpp"

namespace ecosim {

struct ReplayOptions {
  bool headless = false;
  int delay_ms = 100;                 // sumo-gui's delay per step
  int begin_s = 0;                    // first step shown (1 s steps)
  int end_s = -1;                     // last step shown; -1: the episode's end
  std::filesystem::path screenshots;  // a PNG every `every` steps when set (GUI only)
  int every = 10;
  double zoom = 300;                   // sumo-gui zoom in percent, around the ego
  std::filesystem::path gui_settings;  // sumo-gui view settings (the scenario's replay-view.xml)
  bool verify = false;      // read every vehicle back after each step and compare with the record
  SumoScenario scenario{};  // lanes and vehicle types, as the run used them
};

struct ReplayReport {
  int steps = 0;
  int vehicles = 0;
  double max_position_error_m = 0;  // when verifying
  int lane_mismatches = 0;          // when verifying
  int screenshots = 0;
};

// Colours (RGB) used for the ego and for level-0, 1, 2 drivers.
inline constexpr int kEgoColour[3] = {230, 0, 0};
inline constexpr int kLevelColour[3][3] = {{170, 170, 170}, {255, 200, 0}, {0, 140, 255}};

ReplayReport replay_episode(const StoredEpisode& e, const ReplayOptions& o);

}  // namespace ecosim
