#!/usr/bin/python3
"""Drives a DQN model (train.py) through a campaign's cells and episodes into its database.

    build/release/ecosim eval examples/dqn/compare-campaign.yaml --workers 2
    /usr/bin/python3 examples/dqn/evaluate.py examples/dqn/dqn.pt
    /usr/bin/python3 examples/dqn/table.py results/dqn-compare.db

For every n_c of the campaign, episode k is episode k of the campaign's cells at that n_c: the
Env has the campaign's experiment file, seed (ecosim.cell_seed), episode length and SOC range, so
the DQN meets the starts AV w/ e and AV w/o e met (common random numbers). The episodes go to the
campaign's database as runs of kind python, driver "dqn-<first 12 hex of the model's SHA-256>"
(episodes.policy = "python:dqn-..."); a model evaluated again continues where it stopped.
--check-pairing K first drives the campaign's first policy file through K episodes at three
densities from Python and compares them with the campaign's stored episodes.
"""
import argparse
import hashlib
import os
import sqlite3
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import torch  # noqa: E402
import yaml  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import dqn  # noqa: E402
import ecosim  # noqa: E402


def fail(msg):
    print(f"evaluate.py: {msg}", file=sys.stderr)
    sys.exit(2)


def campaign_cells(path):
    """What evaluate needs of a campaign file: its paths (absolute), seed, densities, episodes."""
    try:
        with open(path) as f:
            c = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        fail(f"{path}: {e}")
    base = os.path.dirname(os.path.abspath(path))
    for key in ("scenario", "seed", "episodes_per_cell", "policies"):
        if key not in c:
            fail(f"{path}: expected the key '{key}' (the campaign file of ecosim eval)")
    # The densities as ecosim eval reads them (docs/evaluation.md): a list, or {from, to, step}
    # (default 0..30).
    cars = c.get("cars", {"from": 0, "to": 30})
    if isinstance(cars, dict):
        cars = list(range(int(cars["from"]), int(cars["to"]) + 1, int(cars.get("step", 1))))
    elif not isinstance(cars, list):
        cars = [cars]
    scenario = os.path.join(base, c["scenario"])
    experiment = c.get("experiment")
    out = (c.get("record") or {}).get("out")
    return {
        "scenario": scenario,
        "experiment": os.path.join(base, experiment) if experiment
        else os.path.join(os.path.dirname(scenario), "experiment.yaml"),
        "seed": int(c["seed"]), "episodes": int(c["episodes_per_cell"]), "cars": [int(n) for n in cars],
        "episode_steps": c.get("episode_steps"), "soc_start_pct": c.get("soc_start_pct"),
        "out": os.path.normpath(os.path.join(base, out)) if out else None,
        "first_policy": os.path.join(base, next(iter(c["policies"].values())))
        if isinstance(next(iter(c["policies"].values())), str) else None,
        "first_policy_name": next(iter(c["policies"])),
    }


def env_for(c, cars, **kw):
    settings = {"record.steps": "none"}
    if c["episode_steps"] is not None:
        settings["episode_steps"] = c["episode_steps"]
    if c["soc_start_pct"] is not None:
        settings["ego.soc_start_pct"] = c["soc_start_pct"]
    return ecosim.Env(c["scenario"], config=c["experiment"], cars=cars, vehicle_streams=True,
                      seed=ecosim.cell_seed(c["seed"], cars), settings=settings, **kw)


def check_pairing(c, k, out):
    """The campaign's first policy driven from Python gives its stored episodes, bit for bit."""
    if c["first_policy"] is None:
        fail("--check-pairing: the campaign's first policy is not a policy file")
    if not os.path.exists(out):
        fail(f"--check-pairing: {out}: no such database; run the campaign first (ecosim eval)")
    db = sqlite3.connect(f"file:{out}?mode=ro", uri=True)
    policy = ecosim.Policy(c["first_policy"])
    for cars in (c["cars"][0], c["cars"][len(c["cars"]) // 2], c["cars"][-1]):
        stored = db.execute(
            "SELECT e.episode, e.steps, e.reward_r, e.energy_j FROM campaign_cells cc JOIN episodes e "
            "ON e.run_id = cc.run_id WHERE cc.policy = ? AND cc.cars = ? AND e.episode < ? ORDER BY e.episode",
            (c["first_policy_name"], cars, k)).fetchall()
        if len(stored) < k:
            fail(f"--check-pairing: {out} holds {len(stored)} episodes of {c['first_policy_name']} "
                 f"at n_c = {cars}; run the campaign first")
        with env_for(c, cars, observation="paper") as env:
            for episode, steps, reward, energy in stored:
                env.reset(options={"episode": episode})
                while True:
                    a, p, s = policy.choose(env)
                    _, _, terminated, truncated, info = env.step(a, p, s)
                    if terminated or truncated:
                        break
                got = (info["step"], info["reward_sum"]["r"], info["energy_j"])
                if got != (steps, reward, energy):
                    fail(f"--check-pairing: n_c = {cars}, episode {episode}: Python gives {got}, "
                         f"the campaign stored {(steps, reward, energy)}")
        print(f"pairing: {c['first_policy_name']} from Python = the campaign's, n_c = {cars}, "
              f"episodes 0-{k - 1}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("model", help="a model file of train.py")
    ap.add_argument("--campaign", default=os.path.join(HERE, "compare-campaign.yaml"))
    ap.add_argument("--episodes", type=int, help="per density (default: the campaign's)")
    ap.add_argument("--out", help="results database (default: the campaign's record.out)")
    ap.add_argument("--check-pairing", type=int, default=0, metavar="K")
    a = ap.parse_args(argv)
    torch.set_num_threads(1)
    c = campaign_cells(a.campaign)
    out = a.out or c["out"]
    if out is None:
        fail(f"{a.campaign}: no record.out; pass --out")
    if a.check_pairing:
        check_pairing(c, a.check_pairing, out)
    try:
        net, meta = dqn.load(a.model)
    except (OSError, ValueError) as e:
        fail(str(e))
    with open(a.model, "rb") as f:
        driver = "dqn-" + hashlib.sha256(f.read()).hexdigest()[:12]
    episodes = a.episodes or c["episodes"]
    horizon = meta["horizon_m"]
    print(f"evaluate: {a.model} ({meta['steps']:,} training steps) as driver {driver}: "
          f"{len(c['cars'])} densities x {episodes} episodes into {out}", flush=True)
    t0, done = time.time(), 0
    for cars in c["cars"]:
        # The run is the configuration's and the driver's: what it holds already is not run again.
        with env_for(c, cars, observation="continuous", record=out, driver=driver) as env:
            if env.horizon_m != horizon:
                fail(f"{a.model}: trained with observation.horizon_m = {horizon}, the campaign's is "
                     f"{env.horizon_m}")
            stored = set(env.stored_episodes())
            todo = [k for k in range(episodes) if k not in stored]
            for k in todo:
                obs, info = env.reset(options={"episode": k})
                while True:
                    action = dqn.greedy(net, dqn.scale(obs, horizon), info["action_mask"])
                    obs, _, terminated, truncated, info = env.step(action)
                    if terminated or truncated:
                        break
                done += 1
        if not todo:
            continue
        rate = done / (time.time() - t0)
        print(f"  n_c = {cars:2d}: {len(todo)} episodes ({rate:.1f} episodes/s)", flush=True)
    print(f"evaluate: {done} episodes stored in {out}")


if __name__ == "__main__":
    main()
