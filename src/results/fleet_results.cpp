#include "results/fleet_results.hpp"

#include <array>
#include <string>

#include "powertrain/bev_powertrain.hpp"
#include "results/insert_statement.hpp"

namespace ecosim {
namespace {

struct Group {
  int vehicles = 0, removed = 0;
  double distance_m = 0, energy_j = 0;
  void add(double d, double e, bool was_removed) {
    ++vehicles;
    removed += was_removed ? 1 : 0;
    distance_m += d;
    energy_j += e;
  }
};

}  // namespace

void insert_fleet_energy(SqliteDb& db, std::int64_t run_id, const EpisodeResult& e, bool per_car) {
  if (!e.fleet_counted) return;
  Group all, ego, cars;
  std::array<Group, 3> level;
  ego.add(e.distance_m, e.energy_j, false);
  all.add(e.distance_m, e.energy_j, false);
  for (const CarEnergy& c : e.car_energy) {
    level[static_cast<std::size_t>(c.level)].add(c.distance_m, c.energy_j,
                                                 c.removed_step.has_value());
    all.add(c.distance_m, c.energy_j, c.removed_step.has_value());
    cars.add(c.distance_m, c.energy_j, c.removed_step.has_value());
  }
  InsertStatement f(
      db, "fleet_energy",
      {"run_id", "episode", "fleet", "vehicles", "removed", "distance_m", "energy_j", "mpge"});
  const auto put = [&](const char* name, const Group& g) {
    f.set("run_id", run_id).set("episode", e.spec.index).set("fleet", name);
    f.set("vehicles", g.vehicles).set("removed", g.removed);
    f.set("distance_m", g.distance_m).set("energy_j", g.energy_j);
    f.set("mpge", mpge(g.distance_m, g.energy_j));
    f.insert();
  };
  put("all", all);
  put("ego", ego);
  if (cars.vehicles > 0) put("cars", cars);
  for (std::size_t k = 0; k < 3; ++k) {
    if (level[k].vehicles > 0) put(k == 0 ? "level0" : k == 1 ? "level1" : "level2", level[k]);
  }
  if (!per_car) return;
  InsertStatement per(
      db, "fleet_cars",
      {"run_id", "episode", "vehicle", "level", "distance_m", "energy_j", "removed_step"});
  for (std::size_t i = 0; i < e.car_energy.size(); ++i) {
    const CarEnergy& c = e.car_energy[i];
    per.set("run_id", run_id).set("episode", e.spec.index);
    per.set("vehicle", static_cast<std::int64_t>(i + 1)).set("level", c.level);
    per.set("distance_m", c.distance_m).set("energy_j", c.energy_j);
    if (c.removed_step) {
      per.set("removed_step", *c.removed_step);
    } else {
      per.set_null("removed_step");
    }
    per.insert();
  }
}

}  // namespace ecosim
