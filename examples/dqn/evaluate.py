#!/usr/bin/env python3
"""Drives a DQN model (train.py) through a campaign's cells and episodes into its database.

    build/release/ecosim eval examples/dqn/compare-campaign.yaml --workers 2
    python examples/dqn/evaluate.py examples/dqn/dqn.pt
    python examples/dqn/table.py results/dqn-compare.db

(python: that of the virtual environment the package is installed in, README.md.) The campaign
file is read and planned by ecosim itself (ecosim.Campaign, the cells `ecosim eval` plans). For
every n_c of the campaign, episode k is episode k of the campaign's cells at that n_c: the Env has
the cell's experiment file, seed (ecosim.cell_seed), episode length, SOC range and traffic, so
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

import torch  # noqa: E402

import dqn  # noqa: E402  (beside this script)
import ecosim  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
# The DQN's episodes are stored without their steps, as the campaign's.
RECORD_NO_STEPS = {"record.steps": "none"}


def fail(msg):
    print(f"evaluate.py: {msg}", file=sys.stderr)
    sys.exit(2)


def check_pairing(campaign, k, out):
    """The campaign's first policy driven from Python gives its stored episodes, bit for bit."""
    first = campaign.cells[0]
    if not os.path.isfile(first.ego_policy):
        fail(f"--check-pairing: the campaign's first policy ({first.ego_policy}) is not a policy file")
    if not os.path.exists(out):
        fail(f"--check-pairing: {out}: no such database; run the campaign first (ecosim eval)")
    db = sqlite3.connect(f"file:{out}?mode=ro", uri=True)
    policy = ecosim.Policy(first.ego_policy)
    densities = campaign.densities
    for cars in (densities[0], densities[len(densities) // 2], densities[-1]):
        stored = db.execute(
            "SELECT e.episode, e.steps, e.reward_r, e.energy_j FROM campaign_cells cc JOIN episodes e "
            "ON e.run_id = cc.run_id WHERE cc.policy = ? AND cc.cars = ? AND e.episode < ? ORDER BY e.episode",
            (first.policy, cars, k)).fetchall()
        if len(stored) < k:
            fail(f"--check-pairing: {out} holds {len(stored)} episodes of {first.policy} "
                 f"at n_c = {cars}; run the campaign first")
        with campaign.env(cars, settings=RECORD_NO_STEPS, observation="paper") as env:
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
        print(f"pairing: {first.policy} from Python = the campaign's, n_c = {cars}, "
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
    try:  # read and planned by ecosim itself, as `ecosim eval` reads it
        campaign = ecosim.Campaign(a.campaign, out=a.out)
    except ecosim.InputError as e:
        fail(str(e))
    out = campaign.out
    if a.check_pairing:
        check_pairing(campaign, a.check_pairing, out)
    try:
        net, meta = dqn.load(a.model)
    except (OSError, ValueError) as e:
        fail(str(e))
    with open(a.model, "rb") as f:
        driver = "dqn-" + hashlib.sha256(f.read()).hexdigest()[:12]
    episodes = a.episodes or campaign.episodes_per_cell
    horizon = meta["horizon_m"]
    print(f"evaluate: {a.model} ({meta['steps']:,} training steps) as driver {driver}: "
          f"{len(campaign.densities)} densities x {episodes} episodes into {out}", flush=True)
    t0, done = time.time(), 0
    for cars in campaign.densities:
        # The run is the configuration's and the driver's: what it holds already is not run again.
        with campaign.env(cars, settings=RECORD_NO_STEPS, observation="continuous", record=out,
                          driver=driver) as env:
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
