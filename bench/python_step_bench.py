#!/usr/bin/env python3
"""Steps per second of a Python loop over ecosim.Env against the C++ loop of `ecosim run`, on the
same episodes (issue 22: at least 0.85 of it). Both drive the ego with a constant action, so both
loops run the same traffic draws. The two are timed alternately, ROUNDS times each, and the
ratio of the medians is printed.

  python bench/python_step_bench.py [--episodes 20] [--rounds 3]

with the python of the virtual environment the package is installed in (docs/python.md).
"""
import argparse
import os
import sqlite3
import statistics
import subprocess
import tempfile
import time

import ecosim

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "sumo_scenarios", "highway3", "scenario.sumocfg")


def cpp_steps_per_s(ecosim_bin, episodes, seed):
    with tempfile.TemporaryDirectory() as d:
        db = os.path.join(d, "bench.db")
        t0 = time.perf_counter()
        subprocess.run([ecosim_bin, "run", SCENARIO, "--ego-policy", "constant:maintain",
                        "--episodes", str(episodes), "--seed", str(seed), "--record", "none",
                        "--out", db, "--quiet"], check=True)
        wall = time.perf_counter() - t0
        steps = sqlite3.connect(db).execute("SELECT sum(steps) FROM episodes").fetchone()[0]
    return steps / wall, steps


def python_steps_per_s(episodes, seed):
    t0 = time.perf_counter()
    steps = 0
    with ecosim.Env(SCENARIO) as env:  # started inside the timing, as the binary starts SUMO
        for k in range(episodes):
            env.reset(seed=seed) if k == 0 else env.reset()
            done = False
            while not done:
                _, _, terminated, truncated, _ = env.step(0)
                steps += 1
                done = terminated or truncated
    return steps / (time.perf_counter() - t0), steps


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--ecosim", default=os.path.join(ROOT, "build", "release", "ecosim"))
    a = ap.parse_args()
    cpp, py = [], []
    for _ in range(a.rounds):
        c, cs = cpp_steps_per_s(a.ecosim, a.episodes, a.seed)
        p, ps = python_steps_per_s(a.episodes, a.seed)
        if cs != ps:
            raise SystemExit(f"python_step_bench: the loops ran {ps} and {cs} steps: not the same episodes")
        cpp.append(c)
        py.append(p)
    c, p = statistics.median(cpp), statistics.median(py)
    print(f"episodes {a.episodes} x {a.rounds} rounds, {cs} steps each")
    print(f"C++ loop (ecosim run)   {c:9.0f} steps/s   (rounds: {', '.join(f'{x:.0f}' for x in cpp)})")
    print(f"Python loop (ecosim.Env) {p:8.0f} steps/s   (rounds: {', '.join(f'{x:.0f}' for x in py)})")
    print(f"ratio Python / C++      {p / c:9.2f}   (target >= 0.85)")


if __name__ == "__main__":
    main()
