#!/usr/bin/python3
"""Timed tool: `ecosim eval` episodes per second on 1 and 2 workers on the same campaign, their
ratio (target >= 1.8 on 2 cores), and the projected wall time of the full paper design on one
machine with that many workers.

The campaign is the paper's design (every policy, environment and density of
sumo_scenarios/highway3/paper-campaign.yaml) at a few episodes per cell, so that the mix of cheap
(empty) and dense cells is the full design's. Arms alternate (1, 2, 1, 2, ...), each into a fresh
database; the time is the whole command's wall time (its set-up included); the median of the
repetitions is shown.

    bench/eval_workers_bench.py [--ecosim build/release/ecosim] [--episodes-per-cell 4] [--reps 2]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(ecosim, campaign, episodes, workers, out):
    t = time.monotonic()
    subprocess.run([ecosim, "eval", campaign, "--episodes-per-cell", str(episodes), "--workers",
                    str(workers), "--out", out, "--quiet"], check=True, stdout=subprocess.DEVNULL)
    return time.monotonic() - t


def cells_of(ecosim, campaign, tmp):
    """Cells and the full design's episodes per cell, from a dry database of 1 episode per cell."""
    import sqlite3
    db = os.path.join(tmp, "count.db")
    subprocess.run([ecosim, "eval", campaign, "--episodes-per-cell", "1", "--out", db, "--quiet",
                    "--shard", "1/2"], check=True, stdout=subprocess.DEVNULL)  # shard 1/2: none
    con = sqlite3.connect(db)
    return con.execute("SELECT count(*) FROM campaign_cells").fetchone()[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ecosim", default=os.path.join(TOP, "build/release/ecosim"))
    ap.add_argument("--campaign",
                    default=os.path.join(TOP, "sumo_scenarios/highway3/paper-campaign.yaml"))
    ap.add_argument("--episodes-per-cell", type=int, default=4)
    ap.add_argument("--full-episodes-per-cell", type=int, default=10000)
    ap.add_argument("--reps", type=int, default=2)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        cells = cells_of(a.ecosim, a.campaign, tmp)
        episodes = cells * a.episodes_per_cell
        times = {1: [], 2: []}
        for r in range(a.reps):
            for w in (1, 2):
                out = os.path.join(tmp, f"w{w}-r{r}.db")
                times[w].append(run(a.ecosim, a.campaign, a.episodes_per_cell, w, out))
                print(f"rep {r}: {w} worker(s): {episodes} episodes in {times[w][-1]:.1f} s",
                      file=sys.stderr)
    rate = {w: episodes / statistics.median(t) for w, t in times.items()}
    full = cells * a.full_episodes_per_cell
    print(f"campaign: {os.path.relpath(a.campaign, TOP)}, {cells} cells x "
          f"{a.episodes_per_cell} episodes = {episodes} episodes per arm, {a.reps} repetitions")
    for w in (1, 2):
        print(f"{w} worker(s): {rate[w]:.1f} episodes/s (median of {', '.join(f'{t:.1f}' for t in times[w])} s)")
    ratio = rate[2] / rate[1]
    print(f"ratio 2 workers / 1 worker: {ratio:.2f} (target >= 1.8: {'PASS' if ratio >= 1.8 else 'FAIL'})")
    for w in (1, 2):
        h = full / rate[w] / 3600
        print(f"projected full design ({cells} cells x {a.full_episodes_per_cell} = {full:,} episodes)"
              f" on {w} worker(s): {h:.1f} h")


if __name__ == "__main__":
    main()
