// The C++ core of the Python package `ecosim` (python/ecosim/ wraps it): the ego's
// environment on SUMO (EgoEnv over the one episode loop) and policies by name or file. The
// configuration is read as `ecosim run` reads it: the experiment file beside the scenario (or
// `config`), with "dotted.key=value" settings as `--set` gives them, so errors are the command
// line's.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "episode/ego_env.hpp"
#include "eval/campaign.hpp"
#include "eval/eval_job.hpp"
#include "experiment/episode_setup.hpp"
#include "experiment/policy_factory.hpp"
#include "plan/command_inputs.hpp"
#include "plan/input_cache.hpp"
#include "plan/plan.hpp"
#include "powertrain/bev_powertrain.hpp"
#include "results/episode_results.hpp"
#include "results/run_claim.hpp"
#include "results/sql_intervals.hpp"
#include "results/sqlite_db.hpp"
#include "sumo/sumo_traffic.hpp"
#include "training/training_config.hpp"
#include "util/data_dir.hpp"
#include "util/errors.hpp"
#include "util/utc_time.hpp"

namespace py = pybind11;

namespace ecosim {
namespace {

// libsumo runs one simulation per process: a second environment would share (and break) it.
bool g_env_open = false;

Action action_of(int a) {
  if (a < 0 || a >= kActionCount) {
    std::string names;
    for (int k = 0; k < kActionCount; ++k) {
      names += (k ? ", " : "") + std::to_string(k) + " " +
               std::string(action_name(static_cast<Action>(k)));
    }
    throw InputError("action: expected one of " + names + ", found " + std::to_string(a));
  }
  return static_cast<Action>(a);
}

py::dict reward_dict(const RewardComponents& r) {
  py::dict d;
  // The spec's names (section 6): c, v, h, u, e, R1, R2 = w5 e, and R.
  const auto values = r.values();
  for (std::size_t i = 0; i < values.size(); ++i) {
    d[py::str(std::string(RewardComponents::kNames[i]))] = values[i];
  }
  return d;
}

class PyEnv {
 public:
  // `record`: a results database the finished episodes go to, as a run of kind python whose
  // identity is the configuration's and `driver`, the name of what drives the ego.
  PyEnv(const std::string& scenario, const std::string& config,
        const std::vector<std::string>& sets, int observation_count, const std::string& record,
        const std::string& driver, bool vehicle_streams) {
    if (g_env_open) {
      throw Error(
          "ecosim.Env: this process already has an open Env, and libsumo holds one simulation "
          "per process; close it first (env.close()), or run each Env in a process of its own");
    }
    PlanRequest r;
    r.kind = record.empty() ? RunKind::Run : RunKind::Python;
    r.config = load_run_or_training_config(scenario, config, sets);  // as `ecosim run --config`
    if (r.config.ego_addon != EgoAddon::None) {
      // The add-on wraps the ego's driver of run and eval; the Env's ego is driven from Python.
      throw InputError(r.config.file.string() +
                       ": ego.addon: expected none in ecosim.Env (the safety add-on wraps the "
                       "ego's driver of `ecosim run` and `eval`), found return_to_lane");
    }
    r.config_role = "experiment";
    r.command_line = "python: ecosim.Env, driver " + driver;
    r.sumo_version = SumoTraffic::version();
    r.vehicle_streams = vehicle_streams;  // true: every vehicle its own stream, as eval's cells
    if (!record.empty()) r.overrides.out = record;
    plan_ = std::make_unique<Plan>(make_plan(std::move(r)));
    // Every input is checked before anything is written, as `ecosim run` does (issue 33 C: a
    // refused network or capacity left an empty unfinished run row).
    traffic_ = make_sumo_traffic(traffic_request(*plan_));
    check_ring_capacity(plan_->config, traffic_->road(), traffic_->vehicle_length_m());
    if (!record.empty()) open_record(driver);
    env_ = std::make_unique<EgoEnv>(*traffic_, *plan_, observation_count);
    g_env_open = true;
  }
  ~PyEnv() {
    try {
      close();
    } catch (const std::exception&) {  // a destructor must not throw; close() says it when called
    }
  }

  // Closes whatever happens while the last episode is stored: an error is raised once, and the
  // Env is closed all the same, so a second close() does nothing and a new Env can be made
  // (issue 33 B).
  void close() {
    if (!env_) return;
    std::exception_ptr error;
    try {
      store_ended();
      if (db_) finish_run(*db_, run_id_, utc_now_iso8601());
    } catch (...) {
      error = std::current_exception();
    }
    ended_ = false;
    db_.reset();
    claim_.reset();
    env_.reset();
    traffic_.reset();
    g_env_open = false;
    if (error) std::rethrow_exception(error);
  }
  EgoEnv& env() {
    if (!env_) throw Error("ecosim.Env: closed");
    return *env_;
  }
  const Plan& plan() const { return *plan_; }
  // The recording's run and the episodes it holds (none without a recording).
  std::int64_t run_id() const { return run_id_; }
  std::vector<int> stored() const { return {stored_.begin(), stored_.end()}; }

  void reset(int episode, std::optional<std::uint64_t> seed) {
    store_ended();
    if (db_) {
      if (seed && *seed != plan_->config.seed) {
        throw InputError("reset: this Env records the episodes of seed " +
                         std::to_string(plan_->config.seed) +
                         " (set seed= when making it), found seed " + std::to_string(*seed));
      }
      if (stored_.count(episode)) {
        throw InputError(plan_->config.out.string() + ": episode " + std::to_string(episode) +
                         " of this run (driver " + driver_ +
                         ") is stored already; give another driver name or database, or reset to "
                         "another episode");
      }
    }
    env().reset(episode, seed);
    ended_ = false;
    finished_.reset();
  }
  std::vector<int> observation() {
    const Observation o = env().observation();
    return {o.values.begin(), o.values.begin() + o.count};
  }
  std::int64_t observation_index() { return env().observation().index(); }
  py::array_t<float> continuous() {
    const auto& v = env().continuous_observation();
    return py::array_t<float>(static_cast<py::ssize_t>(v.size()), v.data());
  }
  std::vector<bool> action_mask() {
    const ActionMask m = env().action_mask();
    std::vector<bool> out;
    for (int a = 0; a < kActionCount; ++a) out.push_back(m.allowed(static_cast<Action>(a)));
    return out;
  }
  py::tuple step(int action, double probability, int source) {
    if (source < 0 || source > 2) {
      throw InputError("source: expected 0 (none), 1 (kept) or 2 (fallback), found " +
                       std::to_string(source));
    }
    return result(env().step(action_of(action), probability, static_cast<PolicySource>(source)));
  }
  // One step in which `driver` decides for the ego inside the loop (EgoEnv::step_with).
  py::tuple step_with(Driver& driver) { return result(env().step_with(driver)); }
  py::dict progress() {
    const EpisodeResult& e = current();
    py::dict d;
    d["episode"] = env().episode_index();
    d["step"] = e.steps;
    const BevState& b = env().battery();
    d["energy_j"] = b.energy_j;
    d["distance_m"] = b.distance_m;
    d["soc_pct"] = b.soc_pct;
    d["reward_sum"] = reward_dict(e.reward_sum);
    const std::optional<double> m = mpge(b.distance_m, b.energy_j);
    d["mpge"] = m ? py::cast(*m) : py::none();
    d["collision_kind"] = e.ego_collision_kind
                              ? py::cast(std::string(collision_kind_name(*e.ego_collision_kind)))
                              : py::none();
    d["lane_changes"] = e.ego_lane_changes;
    return d;
  }
  // Every step of the episode so far as `ecosim run` stores it in ego_steps: (step, action,
  // speed_mps, soc_pct, energy_j, distance_m, reward_r), with the observation index and the
  // action's probability after them.
  std::vector<py::tuple> ego_steps() {
    std::vector<py::tuple> out;
    for (const EgoStepRow& s : current().ego_steps) {
      out.push_back(py::make_tuple(s.step, s.action, s.speed_mps, s.powertrain.soc_pct,
                                   s.powertrain.energy_j, s.powertrain.distance_m, s.reward.total,
                                   s.observation, s.probability));
    }
    return out;
  }

 private:
  py::tuple result(const EgoStepResult& s) {
    ended_ = s.terminated || s.truncated;
    // A recorded episode is stored the moment it ends, as `ecosim run` stores each: a process
    // killed after it (SIGTERM, which Python does not turn into cleanup) keeps it (issue 33 O).
    // Its result stays readable (progress, ego_steps) until the next reset.
    store_ended();
    return py::make_tuple(reward_dict(s.reward), static_cast<int>(s.carried_out), s.terminated,
                          s.truncated);
  }
  // The episode under way, or the recorded one that ended and was stored.
  const EpisodeResult& current() { return finished_ ? *finished_ : env().episode(); }
  void open_record(const std::string& driver) {
    driver_ = driver;
    *plan_->run.run_key += "# driven from Python by " + driver + "\n";
    db_ = std::make_unique<SqliteDb>(SqliteDb::open_for_writing(plan_->config.out));
    const RunHandle h = open_run(*db_, plan_->run);
    run_id_ = h.run_id;
    // The claim `ecosim run` takes: a second writer of this run (another Env with the same
    // driver, or `ecosim run` of it) is refused here, before any work (issue 33 A).
    claim_ = std::make_unique<RunClaim>(plan_->config.out, "run " + std::to_string(run_id_),
                                        std::pair{0, 1});
    stored_ = h.episodes_done;
    if (h.resumed) mark_run_unfinished(*db_, run_id_);
    recorded_ = plan_->config;
    recorded_.ego_policy = "python:" + driver;  // what drove the ego, in episodes.policy
  }
  // An episode that ended (ego collision or its last step) into the database, once.
  void store_ended() {
    if (!db_ || !ended_ || !env_) return;
    ended_ = false;
    finished_ = env_->finish();
    write_episode(*db_, run_id_, recorded_, *finished_,
                  plan_->config.record_steps == RecordSteps::All);
    stored_.insert(env_->episode_index());
  }

  std::unique_ptr<Plan> plan_;
  std::unique_ptr<Traffic> traffic_;
  std::unique_ptr<EgoEnv> env_;
  std::unique_ptr<SqliteDb> db_;
  std::unique_ptr<RunClaim> claim_;  // held while the Env records
  std::int64_t run_id_ = 0;
  std::set<int> stored_;
  std::optional<EpisodeResult> finished_;  // the recorded episode that ended, until the next reset
  ExperimentConfig recorded_;
  std::string driver_;
  bool ended_ = false;
};

// A policy by name or file, or the FSM. A policy chooses one of the seven actions for
// Env.step (choose) or drives a step itself (Env.step_with); the FSM, a controller that commands
// speeds of its own from the neighbours' distances, only drives (step_with), as it drives the ego
// of `ecosim run --ego-policy fsm`.
class PyPolicy {
 public:
  explicit PyPolicy(const std::string& spec) {
    if (spec == "fsm") {
      driver_ = std::make_unique<FsmDriver>();
      return;
    }
    policy_ = make_policy(spec, 0, "policy");
    driver_ = std::make_unique<PolicyDriver>(policy_, /*ego=*/true);
  }
  int observation_count() const { return policy_ ? policy_->observation_count() : 0; }
  std::string name() const { return policy_ ? policy_->name() : "fsm"; }
  Driver& driver() { return *driver_; }
  // The policy's choice for the environment's ego, drawn from the episode's stream as the ego's
  // driver of `ecosim run` draws it: (action, probability, source) for Env.step.
  py::tuple choose(PyEnv& e) {
    if (!policy_) {
      throw InputError(
          "policy fsm: the FSM commands speeds of its own, not one of the seven actions; let it "
          "drive the step instead: env.step_with(policy)");
    }
    EgoEnv& env = e.env();
    Observation o = env.observation();  // a copy: the policy may read fewer values
    o.count = policy_->observation_count();
    const PolicyChoice c = policy_->choose(o, env.action_mask(), env.rng());
    return py::make_tuple(static_cast<int>(c.action), c.probability, static_cast<int>(c.source));
  }

 private:
  std::shared_ptr<const Policy> policy_;  // none for the FSM
  std::unique_ptr<Driver> driver_;
};

// A campaign file's cells as `ecosim eval` plans them (make_cell_plan), for ecosim.Campaign: what
// an Env needs to play a cell's episodes from Python. `out` replaces the campaign's record.out.
py::dict campaign_cells(const std::string& path, const std::string& out) {
  const Campaign c = load_campaign(path);
  EvalOptions options;
  if (!out.empty()) options.out = out;
  const EvalSettings s = eval_settings(c, options);
  InputCache inputs;  // each policy file read once for all cells
  py::list cells;
  for (const CampaignCell& cell : c.cells) {
    const ExperimentConfig config = make_cell_plan(c, cell, s, &inputs).config;
    py::dict d;
    d["policy"] = cell.policy;
    d["environment"] = cell.environment;
    d["cars"] = cell.cars;
    d["ego_policy"] = config.ego_policy;
    d["seed"] = config.seed;
    d["episodes"] = config.episodes;
    d["episode_steps"] = config.episode_steps;
    d["soc_start_pct"] = py::make_tuple(config.soc_start_min_pct, config.soc_start_max_pct);
    d["mix"] = config.mix;
    d["level_policies"] = config.level_policy;
    d["scenario"] = config.sumocfg.string();
    d["experiment"] = config.file.string();
    cells.append(d);
  }
  py::dict d;
  d["name"] = c.name;
  d["file"] = c.file.string();
  d["seed"] = c.seed;
  d["episodes_per_cell"] = s.episodes;
  d["out"] = s.out.string();
  d["cells"] = cells;
  return d;
}

}  // namespace
}  // namespace ecosim

PYBIND11_MODULE(_ecosim, m) {
  using namespace ecosim;
  m.doc() = "ecosim's C++ core: the ego's environment on SUMO and policies (see ecosim.Env)";
  // A bad input is a ValueError with the command line's message; a failure at run time a
  // RuntimeError.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });
  std::vector<std::string> actions;
  for (int a = 0; a < kActionCount; ++a) actions.emplace_back(action_name(static_cast<Action>(a)));
  m.attr("ACTIONS") = actions;
  m.def(
      "cell_seed", &cell_seed, py::arg("campaign_seed"), py::arg("cars"),
      "The seed of a campaign's cells at density n_c (common random numbers, docs/evaluation.md)");
  m.def("campaign_cells", &campaign_cells, py::arg("path"), py::arg("out") = "",
        "A campaign file's cells as `ecosim eval` plans them (see ecosim.Campaign)");
  m.def(
      "_rate_sql",
      [](const std::string& k, const std::string& n) {
        const RateSql r = wilson_sql(k, n);
        return py::make_tuple(z_table_sql(), r.estimate, r.lo, r.hi);
      },
      py::arg("k"), py::arg("n"),
      "The views' SQL of a rate and its Wilson interval (ecosim.stats.wilson evaluates it)");
  m.def(
      "set_data_dir", [](const std::string& dir) { set_data_dir(dir); }, py::arg("dir"),
      "The directory of the shipped vehicles and drive cycles ($ECOSIM_DATA_DIR comes first)");
  py::class_<PyEnv>(m, "_Env")
      .def(py::init<const std::string&, const std::string&, const std::vector<std::string>&, int,
                    const std::string&, const std::string&, bool>())
      .def("close", &PyEnv::close)
      .def("reset", &PyEnv::reset, py::arg("episode"), py::arg("seed") = py::none())
      .def("observation", &PyEnv::observation)
      .def("observation_index", &PyEnv::observation_index)
      .def("continuous", &PyEnv::continuous)
      .def("action_mask", &PyEnv::action_mask)
      .def("step", &PyEnv::step, py::arg("action"), py::arg("probability") = std::nan(""),
           py::arg("source") = 0)
      .def("step_with", [](PyEnv& e, PyPolicy& p) { return e.step_with(p.driver()); })
      .def("progress", &PyEnv::progress)
      .def("ego_steps", &PyEnv::ego_steps)
      .def("run_id", &PyEnv::run_id)
      .def("stored", &PyEnv::stored)
      .def("running", [](PyEnv& e) { return e.env().running(); })
      .def("seed", [](const PyEnv& e) { return e.plan().config.seed; })
      .def("episode_steps", [](const PyEnv& e) { return e.plan().config.episode_steps; })
      .def("horizon_m", [](const PyEnv& e) { return e.plan().config.observation.horizon_m; });
  py::class_<PyPolicy>(m, "_Policy")
      .def(py::init<const std::string&>())
      .def("observation_count", &PyPolicy::observation_count)
      .def("name", &PyPolicy::name)
      .def("choose", &PyPolicy::choose);
}
