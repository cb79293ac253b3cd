"""The Python API (issue 22) against the binary: the same episodes as `ecosim run`, repeatable
resets, the command line's error messages, one Env per process. Run by CTest (python_api) with
ECOSIM set to the binary, against the package installed from the build's wheel into a virtual
environment (tests/python/run_installed.sh)."""
import importlib.util
import os
import math
import sqlite3
import subprocess
import sys

import numpy as np
import pytest

import ecosim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(ROOT, "sumo_scenarios", "highway3", "scenario.sumocfg")
AV = os.path.join(ROOT, "policies", "av_with_e.policy")
ECOSIM = os.environ.get("ECOSIM", os.path.join(ROOT, "build", "release", "ecosim"))


def drive(env, policy, episodes, seed, within=False):
    """Every step of `episodes` episodes from reset(seed=seed), driven by `policy`: by its choice
    (env.step), or within=True from inside the loop (env.step_with)."""
    out = []
    for k in range(episodes):
        env.reset(seed=seed) if k == 0 else env.reset()
        terminated = truncated = False
        while not (terminated or truncated):
            if within:
                _, _, terminated, truncated, info = env.step_with(policy)
            else:
                _, _, terminated, truncated, info = env.step(*policy.choose(env))
        out.append((env.ego_steps(), info))
    return out


def expect_the_rows_of_ecosim_run(tmp_path, spec, episodes, within):
    """Env driven by Policy(spec) gives, bit for bit (the same doubles, not close ones), the
    ego_steps rows and episode sums `ecosim run --ego-policy spec --seed 5` stores. Returns the
    Env's episodes."""
    db = tmp_path / "run.db"
    subprocess.run([ECOSIM, "run", SCENARIO, "--episodes", str(episodes), "--episode-steps",
                    "100", "--seed", "5", "--ego-policy", spec, "--record", "all", "--out",
                    str(db), "--quiet"], check=True)
    con = sqlite3.connect(db)
    with ecosim.Env(SCENARIO, episode_steps=100, ego_policy=spec) as env:
        got = drive(env, ecosim.Policy(spec), episodes, seed=5, within=within)
    for k, (rows, info) in enumerate(got):
        stored = con.execute("SELECT step, action, speed_mps, soc_pct, energy_j, distance_m, "
                             "reward_r FROM ego_steps WHERE episode = ? ORDER BY step",
                             (k,)).fetchall()
        assert [r[:7] for r in rows] == stored, f"episode {k}"
        e = con.execute("SELECT steps, energy_j, distance_m, reward_r, ego_lane_changes "
                        "FROM episodes WHERE episode = ?", (k,)).fetchone()
        assert (info["step"], info["energy_j"], info["distance_m"], info["reward_sum"]["r"],
                info["lane_changes"]) == e, f"episode {k}"
    return got


def test_the_shipped_av_policy_drives_the_episodes_of_ecosim_run(tmp_path):
    got = expect_the_rows_of_ecosim_run(tmp_path, AV, 20, within=False)
    assert sum(len(rows) for rows, _ in got) > 1000


@pytest.mark.parametrize("spec", ["fsm", AV])
def test_a_policy_driving_the_steps_gives_the_episodes_of_ecosim_run(tmp_path, spec):
    """Env.step_with(Policy(p)) for 10 episodes: ecosim run --ego-policy p's rows; for the FSM,
    whose speeds are its own, the only way to drive the Env with it."""
    got = expect_the_rows_of_ecosim_run(tmp_path, spec, 10, within=True)
    if spec == "fsm":  # its speeds are not the seven actions': the steps show it
        assert len({r[2] for rows, _ in got for r in rows}) > 50


def test_reset_with_a_seed_is_repeatable():
    with ecosim.Env(SCENARIO, episode_steps=40) as env:
        first = drive(env, ecosim.Policy("random"), 2, seed=11)
        again = drive(env, ecosim.Policy("random"), 2, seed=11)
        other = drive(env, ecosim.Policy("random"), 1, seed=12)
    assert [r for r, _ in first] == [r for r, _ in again]
    assert first[0][0] != other[0][0]


def test_a_bad_key_gives_the_command_lines_message():
    cli = subprocess.run([ECOSIM, "run", SCENARIO, "--set", "observation.close_m=abc"],
                         capture_output=True, text=True)
    assert cli.returncode == 2
    with pytest.raises(ValueError) as e:
        ecosim.Env(SCENARIO, observation__close_m="abc")
    assert cli.stderr.strip() == "ecosim: error: " + str(e.value)
    with pytest.raises(ValueError, match="unknown key 'nonsense'"):
        ecosim.Env(SCENARIO, nonsense=1)


def test_a_bad_action_is_refused_and_a_forbidden_one_is_carried_out_as_maintain():
    with ecosim.Env(SCENARIO, episode_steps=20) as env:
        _, info = env.reset(seed=1)
        with pytest.raises(ValueError, match="action: expected one of 0 maintain"):
            env.step(7)
        with pytest.raises(ValueError, match="action: expected a whole number"):
            env.step(1.5)
        for k in range(50):
            mask = info["action_mask"]
            if not mask.all():
                forbidden = int((~mask).nonzero()[0][0])
                _, _, _, _, info = env.step(forbidden)
                assert info["carried_out"] == 0
                break
            _, info = env.reset()
        else:
            pytest.fail("no state with a forbidden action: the test proves nothing")


def test_a_second_env_in_one_process_is_refused_until_the_first_is_closed():
    env = ecosim.Env(SCENARIO)
    with pytest.raises(RuntimeError, match="one simulation per process"):
        ecosim.Env(SCENARIO)
    env.close()
    ecosim.Env(SCENARIO).close()


def test_the_continuous_observation_and_the_spaces():
    with ecosim.Env(SCENARIO, observation="continuous", episode_steps=5) as env:
        obs, info = env.reset(seed=3)
        assert obs.dtype.name == "float32" and obs.shape == (13,)
        assert env.observation_space.contains(obs)
        assert 0 <= obs[10] <= 2 and obs[11] > 0 and 15 <= obs[12] <= 90
        assert env.action_space.n == 7 and len(info["action_mask"]) == 7
    with pytest.raises(ValueError, match="the FSM commands speeds of its own"):
        with ecosim.Env(SCENARIO, episode_steps=5) as env:
            env.reset(seed=3)
            ecosim.Policy("fsm").choose(env)


def test_a_vec_env_plays_the_episodes_of_one_env_in_its_workers():
    """Worker i plays episodes i, i + 2, ...: with a constant action, the rewards of episodes 0-3
    from two workers are those of one Env."""
    def one_env():
        with ecosim.Env(SCENARIO, episode_steps=15) as env:
            totals = []
            for k in range(4):
                env.reset(seed=9) if k == 0 else env.reset()
                done, total = False, 0.0
                while not done:
                    _, r, term, trunc, _ = env.step(1)
                    total += r
                    done = term or trunc
                totals.append(total)
            return totals

    expected = one_env()
    with ecosim.VecEnv(2, SCENARIO, episode_steps=15) as venv:
        obs, _ = venv.reset(seed=9)
        assert obs.shape == (2, 13)
        totals, running = [[], []], [0.0, 0.0]
        while min(len(t) for t in totals) < 2:
            _, rewards, term, trunc, _ = venv.step([1, 1])
            for i in range(2):
                running[i] += rewards[i]
                if term[i] or trunc[i]:
                    totals[i].append(running[i])
                    running[i] = 0.0
    assert [totals[0][0], totals[1][0], totals[0][1], totals[1][1]] == expected


def test_a_recorded_python_run_is_listed_and_replayed_by_the_binary(tmp_path):
    db = tmp_path / "py.db"

    def play(episodes):
        with ecosim.Env(SCENARIO, episode_steps=20, record=db, driver="accelerate-always") as env:
            for _ in range(episodes):
                env.reset()
                done = False
                while not done:
                    _, _, terminated, truncated, _ = env.step(1)
                    done = terminated or truncated

    play(3)
    listing = subprocess.run([ECOSIM, "episodes", str(db)], capture_output=True, text=True,
                             check=True).stdout
    assert listing.count("python:accelerate-always") == 3
    con = sqlite3.connect(db)
    assert con.execute("SELECT kind, command_line FROM runs").fetchall() == [
        ("python", "python: ecosim.Env, driver accelerate-always")]
    replay = subprocess.run([ECOSIM, "replay", str(db), "--episode", "2", "--headless"],
                            capture_output=True, text=True)
    assert replay.returncode == 0, replay.stderr
    # The same driver again: episode 0 is stored, and is not written twice.
    with pytest.raises(ValueError, match="episode 0 of this run .* is stored already"):
        play(1)
    assert con.execute("SELECT count(*) FROM episodes").fetchone() == (3,)
    # What a script needs to continue where it stopped: the stored episodes and the run's row.
    with ecosim.Env(SCENARIO, episode_steps=20, record=db, driver="accelerate-always") as env:
        assert env.stored_episodes() == [0, 1, 2]
        assert env.run_id() == con.execute("SELECT run_id FROM episodes LIMIT 1").fetchone()[0]


def test_the_safety_add_on_is_refused_in_an_env():
    """It wraps the ego's driver of run and eval; an Env's ego is driven from Python."""
    with pytest.raises(ValueError, match="ego.addon: expected none in ecosim.Env"):
        ecosim.Env(SCENARIO, settings={"ego.addon": "return_to_lane"})


GYM_CHECK = """
import gymnasium, ecosim
assert gymnasium.registry[ecosim.GYM_ID].kwargs == {"scenario": ecosim.SCENARIO}
env = gymnasium.make(ecosim.GYM_ID, observation="continuous", cars=5, episode_steps=4)
assert isinstance(env, gymnasium.Env) and isinstance(env, ecosim.Env)
assert isinstance(env.action_space, gymnasium.spaces.Discrete) and env.action_space.n == 7
assert isinstance(env.observation_space, gymnasium.spaces.Box)
obs, info = env.reset(seed=3)
assert env.np_random is not None and env.observation_space.contains(obs)
first = obs
for _ in range(4):
    obs, reward, terminated, truncated, info = env.step(0)
assert truncated and not terminated
again, _ = env.reset(seed=3)
assert (again == first).all()
env.close()
print("ok")
"""


def test_with_gymnasium_importable_env_is_a_gymnasium_env_registered_under_its_id():
    """Against tests/python/stand_in/gymnasium (Debian 12 has no gymnasium): Env subclasses
    gymnasium.Env, takes gymnasium's spaces and is made by gymnasium.make(ecosim.GYM_ID)."""
    stand_in = os.path.join(os.path.dirname(os.path.abspath(__file__)), "stand_in")
    env = dict(os.environ, PYTHONPATH=stand_in + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run([sys.executable, "-c", GYM_CHECK], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "ok"
    # Without it (as on Debian 12), the package's own base and spaces.
    if importlib.util.find_spec("gymnasium") is None:
        assert ecosim.Env.__mro__[1] is object


SMALL_CAMPAIGN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "small-campaign.yaml")


def test_with_vehicle_streams_and_the_cell_seed_env_gives_the_campaigns_episodes(tmp_path):
    """ecosim eval gives every vehicle a stream of its own; Env(vehicle_streams=True) with
    seed=cell_seed(campaign seed, n_c) then plays its cells' episodes, bit for bit, and without
    vehicle_streams `ecosim run`'s, which differ."""
    db = str(tmp_path / "campaign.db")
    subprocess.run([ECOSIM, "eval", SMALL_CAMPAIGN, "--out", db, "--quiet"], check=True)
    stored = sqlite3.connect(db).execute(
        "SELECT c.cars, e.episode, e.steps, e.reward_r, e.energy_j FROM campaign_cells c JOIN "
        "episodes e ON e.run_id = c.run_id WHERE c.policy = 'av_with_e' ORDER BY c.cars, e.episode").fetchall()
    assert len(stored) == 4
    policy = ecosim.Policy(AV)

    def play(env, k):
        """Episode k with the shipped AV w/ e; what the ego observed at every step, and the end."""
        obs, _ = env.reset(options={"episode": k})
        observed = [repr(obs)]
        done = False
        while not done:
            a, p, s = policy.choose(env)
            obs, _, terminated, truncated, info = env.step(a, p, s)
            observed.append(repr(obs))
            done = terminated or truncated
        return observed, info

    for cars in (0, 20):
        with ecosim.Env(SCENARIO, cars=cars, seed=ecosim.cell_seed(7000, cars), episode_steps=40,
                        vehicle_streams=True) as env:
            for k in range(2):
                _, info = play(env, k)
                got = (cars, k, info["step"], info["reward_sum"]["r"], info["energy_j"])
                assert got == stored[(cars > 0) * 2 + k]
    # Without vehicle_streams the run's shared stream gives the traffic other decisions, which the
    # ego comes to see (over 200 steps: in 40 the ego may meet none of them).
    differs = 0
    for k in range(2):
        seen = []
        for streams in (True, False):
            with ecosim.Env(SCENARIO, cars=20, seed=ecosim.cell_seed(7000, 20), episode_steps=200,
                            vehicle_streams=streams) as env:
                seen.append(play(env, k)[0])
        differs += seen[0] != seen[1]
    assert differs > 0


def test_the_package_ships_the_ring_and_the_files_its_experiment_names():
    """ecosim.SCENARIO, POLICIES and DATA_DIR are the package's own copies (no path of the source
    tree it was built from), the same bytes as the source's, and give the same episodes."""
    package = os.path.dirname(os.path.abspath(ecosim.__file__))
    for path in (ecosim.SCENARIO, ecosim.POLICIES, ecosim.DATA_DIR):
        assert os.path.commonpath([package, path]) == package, path
    shipped = ["sumo_scenarios/highway3/" + f for f in
               ("scenario.sumocfg", "ring.net.xml", "vehicles.rou.xml", "experiment.yaml")]
    shipped += ["policies/" + f for f in ("av_with_e.policy", "av_without_e.policy",
                                          "level1.policy", "level2.policy")]
    shipped += ["data/vehicles/leaf40/vehicle.yaml", "data/cycles/udds.csv"]
    for name in shipped:
        with open(os.path.join(package, "share", name), "rb") as a, open(os.path.join(ROOT, name), "rb") as b:
            assert a.read() == b.read(), name
    episodes = []
    for scenario, av in ((SCENARIO, AV), (ecosim.SCENARIO, os.path.join(ecosim.POLICIES, "av_with_e.policy"))):
        with ecosim.Env(scenario, episode_steps=10) as env:
            episodes.append(drive(env, ecosim.Policy(av), 1, seed=3)[0][0])
    assert episodes[0] == episodes[1]


def test_a_campaigns_cells_are_those_ecosim_eval_plans(tmp_path):
    """ecosim.Campaign reads the campaign file as `ecosim eval` does (make_cell_plan), and
    Campaign.env(n_c) plays the episodes its cells at n_c stored."""
    db = str(tmp_path / "campaign.db")
    c = ecosim.Campaign(SMALL_CAMPAIGN, out=db)
    assert (c.name, c.seed, c.episodes_per_cell, c.out) == ("python-small", 7000, 2, db)
    assert [(x.policy, x.environment, x.cars) for x in c.cells] == [
        ("av_with_e", "mix", 0), ("av_with_e", "mix", 20),
        ("av_without_e", "mix", 0), ("av_without_e", "mix", 20)]
    assert c.densities == [0, 20]
    cell = c.cell(20, policy="av_without_e")
    assert cell.seed == ecosim.cell_seed(7000, 20) and cell.episodes == 2
    assert (cell.episode_steps, cell.soc_start_pct, cell.mix) == (40, (15, 90), (0.15, 0.55, 0.30))
    assert os.path.samefile(cell.scenario, SCENARIO)
    assert os.path.samefile(cell.ego_policy, os.path.join(ROOT, "policies", "av_without_e.policy"))
    assert os.path.samefile(cell.level_policies[1], os.path.join(ROOT, "policies", "level1.policy"))
    assert ecosim.Campaign(SMALL_CAMPAIGN).out == os.path.join(os.path.dirname(SMALL_CAMPAIGN),
                                                               "python-small.db")
    with pytest.raises(ValueError, match="no cell at n_c = 5"):
        c.env(5)

    subprocess.run([ECOSIM, "eval", SMALL_CAMPAIGN, "--out", db, "--quiet"], check=True)
    stored = sqlite3.connect(db).execute(
        "SELECT e.episode, e.steps, e.reward_r, e.energy_j FROM campaign_cells c JOIN episodes e "
        "ON e.run_id = c.run_id WHERE c.policy = 'av_with_e' AND c.cars = 20 ORDER BY e.episode").fetchall()
    policy = ecosim.Policy(AV)
    with c.env(20) as env:
        for k, steps, reward, energy in stored:
            env.reset(options={"episode": k})
            done = False
            while not done:
                _, _, terminated, truncated, info = env.step(*policy.choose(env))
                done = terminated or truncated
            assert (info["step"], info["reward_sum"]["r"], info["energy_j"]) == (steps, reward, energy)


def test_a_bad_campaign_file_is_refused_with_the_message_of_ecosim_eval(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = open(SMALL_CAMPAIGN).read().replace("../../", ROOT + "/")
    bad.write_text(text.replace("seed: 7000", "seed: -1"))
    with pytest.raises(ValueError, match="seed"):
        ecosim.Campaign(bad, out=str(tmp_path / "x.db"))


# Issue 33 F-K: Python arguments are checked at the boundary with ecosim's messages.
def test_env_arguments_are_checked_at_the_boundary():
    with ecosim.Env(SCENARIO, cars=np.int64(5), episode_steps=5) as env:  # K: numpy scalars
        for bad in (1.5, "3", True):  # J: a seed is a whole number
            with pytest.raises(ValueError, match="seed: expected a whole number in"):
                env.reset(seed=bad)
        with pytest.raises(ValueError, match=r"seed: expected a whole number in \[0, 9007199254740992\]"):
            env.reset(seed=2 ** 63)
        with pytest.raises(ValueError, match="options\\['episode'\\]: expected a whole number"):
            env.reset(options={"episode": 1.5})
        with pytest.raises(ValueError, match="options\\['episode'\\]: expected a whole number"):
            env.reset(options={"episode": 2 ** 31})
        env.reset(seed=1)
        for p in (math.inf, -1, 2, 1e308):  # I: a probability is in [0, 1] or nan
            with pytest.raises(ValueError, match="probability: expected a number in \\[0, 1\\] or nan"):
                env.step(0, p, 1)
        with pytest.raises(ValueError, match="action: expected a whole number in \\[0, 6\\]"):
            env.step(2 ** 31)  # K: not pybind11's dump
        env.step(0, 0.5, 1)  # and the Env goes on
    for args in ((-1, 5), (1, -1), (1, 10 ** 6), (1.5, 5)):  # K
        with pytest.raises(ValueError, match="(campaign_seed|cars): expected a whole number"):
            ecosim.cell_seed(*args)


def test_a_vec_env_checks_its_actions_and_survives_a_refused_step():
    with ecosim.VecEnv(2, SCENARIO, episode_steps=10) as venv:
        with pytest.raises(RuntimeError, match="no episode under way"):
            venv.step([0, 0])  # G: the worker's error reaches the caller
        venv.reset(seed=3)
        for bad in ([0.5, 1.7], ["1", "2"], [1, True], [0, 9]):  # F and G
            with pytest.raises(ValueError, match="action: expected a whole number in \\[0, 6\\]"):
                venv.step(bad)
        obs, rewards, _, _, _ = venv.step([0, 1])  # and it goes on
        assert obs.shape == (2, 13) and rewards.shape == (2,)
    with pytest.raises(ValueError, match="n: expected a whole number in \\[1, 256\\]"):
        ecosim.VecEnv(10 ** 6, SCENARIO)  # H: n is bounded
    with pytest.raises(ValueError, match="traffic.cars"):  # H: the worker's message, not a reset pipe
        ecosim.VecEnv(2, SCENARIO, cars=5000)


# Issue 33 A-C: the Python recorder writes like `ecosim run`.
def test_a_second_writer_of_a_recorded_run_is_refused_before_work(tmp_path):
    db = tmp_path / "r.db"
    with ecosim.Env(SCENARIO, episode_steps=5, record=db, driver="same") as env:
        env.reset(seed=env._seed)
        # A: another process recording the same run (the same configuration and driver) is refused
        # at once, naming the run, and loses nothing (it did no work).
        code = ("import ecosim, sys\n"
                "try:\n"
                f"    ecosim.Env({SCENARIO!r}, episode_steps=5, record={str(db)!r}, driver='same')\n"
                "except ValueError as e:\n"
                "    print(e); sys.exit(3)\n")
        other = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                               env={**os.environ}, timeout=120)
        assert other.returncode == 3, other.stderr
        assert "is being written by another ecosim process" in other.stdout
        while True:
            _, _, term, trunc, _ = env.step(0)
            if term or trunc:
                break
    with sqlite3.connect(db) as con:
        assert con.execute("SELECT count(*) FROM episodes").fetchone()[0] == 1
        assert con.execute("SELECT count(*) FROM runs WHERE finished_at IS NULL").fetchone()[0] == 0


def test_a_failed_close_still_closes_and_a_refused_env_writes_nothing(tmp_path):
    db = tmp_path / "r.db"
    env = ecosim.Env(SCENARIO, episode_steps=3, record=db, driver="d")
    env.reset()
    while True:
        _, _, term, trunc, _ = env.step(0)
        if term or trunc:
            break
    # B: closing the run fails (a trigger refuses its update, as a full disk would).
    with sqlite3.connect(db) as con:
        assert con.execute("SELECT count(*) FROM episodes").fetchone()[0] == 1  # stored at its end
        con.execute("CREATE TRIGGER refuse BEFORE UPDATE ON runs "
                    "BEGIN SELECT RAISE(ABORT, 'refused by the test'); END")
    with pytest.raises(Exception, match="refused by the test"):
        env.close()
    env.close()  # does nothing now
    with pytest.raises(RuntimeError, match="closed"):
        env.reset()
    ecosim.Env(SCENARIO, episode_steps=3).close()  # and a new Env can be made
    # C: settings refused at construction write nothing to the database.
    fresh = tmp_path / "fresh.db"
    with pytest.raises(ValueError, match="min_gap_m"):
        ecosim.Env(SCENARIO, record=fresh, initial_state__min_gap_m=1000)
    if fresh.exists():
        with sqlite3.connect(fresh) as con:
            tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master")}
            assert "runs" not in tables or con.execute("SELECT count(*) FROM runs").fetchone()[0] == 0


def test_an_ended_episode_is_stored_at_once_and_survives_sigterm(tmp_path):
    """Issue 33 O: a process killed by SIGTERM after an episode ended kept nothing of it."""
    db = tmp_path / "r.db"
    code = ("import ecosim, os, signal\n"
            f"env = ecosim.Env({SCENARIO!r}, episode_steps=4, record={str(db)!r}, driver='t')\n"
            "env.reset()\n"
            "while True:\n"
            "    _, _, term, trunc, _ = env.step(0)\n"
            "    if term or trunc:\n"
            "        break\n"
            "assert len(env.ego_steps()) > 0  # still readable after it was stored\n"
            "os.kill(os.getpid(), signal.SIGTERM)\n")
    killed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            env={**os.environ}, timeout=120)
    assert killed.returncode == -15, killed.stderr
    with sqlite3.connect(db) as con:
        assert con.execute("SELECT count(*) FROM episodes").fetchone()[0] == 1
