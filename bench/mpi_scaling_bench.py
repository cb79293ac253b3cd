#!/usr/bin/python3
"""Timed tool: `ecosim eval` over MPI ranks. Prints, in one run, episodes/s for 1 process and for
1, 2 and 3 MPI ranks (`mpirun -np N`, oversubscribed past the cores) on the same campaign, the
parallel efficiency at 2 ranks (rate(2 ranks) / (2 x rate(1 process)); target >= 90 %), rank 0's
ingest ceiling (bench/ingest_bench: episodes/s it can receive and commit when no rank simulates,
from synthetic batches of the campaign's own episodes) and the rank count at which rank 0 would
bind (ceiling / the episodes/s of one process, one core).

The campaign is the paper's design (sumo_scenarios/highway3/paper-campaign.yaml: every policy,
environment and density) at a few episodes per cell, so that cheap and dense cells mix as in the
full design. Arms alternate; each writes a fresh database; times are whole commands (start-up
included); the median of the repetitions is shown.

    bench/mpi_scaling_bench.py [--episodes-per-cell 4] [--reps 2]
"""
import argparse
import os
import sqlite3
import statistics
import subprocess
import sys
import tempfile
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ecosim", default=os.path.join(TOP, "build/release/ecosim"))
    ap.add_argument("--ingest-bench", default=os.path.join(TOP, "build/release/bench/ingest_bench"))
    ap.add_argument("--campaign",
                    default=os.path.join(TOP, "sumo_scenarios/highway3/paper-campaign.yaml"))
    ap.add_argument("--episodes-per-cell", type=int, default=4)
    ap.add_argument("--reps", type=int, default=2)
    a = ap.parse_args()
    mpirun = ["mpirun", "--oversubscribe"] + (["--allow-run-as-root"] if os.getuid() == 0 else [])
    arms = [("1 process", []), ("1 MPI rank", mpirun + ["-np", "1"]),
            ("2 MPI ranks", mpirun + ["-np", "2"]), ("3 MPI ranks", mpirun + ["-np", "3"])]
    times = {name: [] for name, _ in arms}
    with tempfile.TemporaryDirectory() as tmp:
        episodes = None
        for r in range(a.reps):
            for name, prefix in arms:
                out = os.path.join(tmp, f"{len(times[name])}-{name.replace(' ', '_')}.db")
                t = time.monotonic()
                subprocess.run(prefix + [a.ecosim, "eval", a.campaign, "--episodes-per-cell",
                                         str(a.episodes_per_cell), "--out", out, "--quiet"],
                               check=True, stdout=subprocess.DEVNULL)
                times[name].append(time.monotonic() - t)
                con = sqlite3.connect(out)
                episodes = con.execute("SELECT count(*) FROM episodes").fetchone()[0]
                print(f"rep {r}: {name}: {episodes} episodes in {times[name][-1]:.1f} s",
                      file=sys.stderr)
        template = out
        ingest = subprocess.run([a.ingest_bench, "--from", template], check=True,
                                capture_output=True, text=True).stdout
    ceiling = float(ingest.strip().splitlines()[-1].split()[2])
    rate = {name: episodes / statistics.median(t) for name, t in times.items()}
    print(f"campaign: {os.path.relpath(a.campaign, TOP)} at {a.episodes_per_cell} episodes per "
          f"cell = {episodes} episodes per arm, {a.reps} repetitions, {os.cpu_count()} cores")
    for name, _ in arms:
        print(f"{name:12s}: {rate[name]:7.1f} episodes/s (median of "
              f"{', '.join(f'{t:.1f}' for t in times[name])} s)")
    eff = rate["2 MPI ranks"] / (2 * rate["1 process"])
    print(f"parallel efficiency at 2 ranks: {100 * eff:.0f} % (target >= 90 %: "
          f"{'PASS' if eff >= 0.9 else 'FAIL'})")
    print(f"rank 0 ingest ceiling: {ceiling:.0f} episodes/s ({ingest.strip().splitlines()[-1]})")
    ranks = ceiling / rate["1 process"]
    print(f"rank 0 binds at about {ranks:.0f} ranks of {rate['1 process']:.1f} episodes/s each "
          f"(target >= 1000: {'PASS' if ranks >= 1000 else 'FAIL'})")


if __name__ == "__main__":
    main()
