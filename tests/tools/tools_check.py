#!/usr/bin/python3
"""The study tools against the binary (issue 21), without pytest: tools/sanity-eval.sh on a small
campaign prints the cells of cell_metrics; the run_rewards view equals the ratio estimator with its
delta-method interval computed here from the episodes of a run of a training file (`ecosim run
--config X.train.yaml`, the run tools/policy-reward.sh makes); tools/report/results_views.py
finds a training run by its input file.

    tests/tools/tools_check.py --ecosim BUILD/ecosim

Exits 0 when every check holds, 1 naming the first that does not.
"""
import argparse
import math
import pathlib
import re
import sqlite3
import subprocess
import sys
import tempfile

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "report"))
import results_views  # noqa: E402

HIGHWAY = REPO / "sumo_scenarios" / "highway3"
POLICIES = REPO / "policies"


def check(ok, what):
    if not ok:
        sys.exit(f"tools_check: {what}")


def sanity_eval(ecosim, tmp):
    text = (HIGHWAY / "sanity-campaign.yaml").read_text()
    # The same campaign with absolute paths (it lies elsewhere) and two episodes per cell.
    text = text.replace("scenario: scenario.sumocfg", f"scenario: {HIGHWAY}/scenario.sumocfg")
    text = text.replace("experiment: experiment.yaml", f"experiment: {HIGHWAY}/experiment.yaml")
    text = text.replace("../../policies/", f"{POLICIES}/")
    text = text.replace("../../results/sanity-eval.db", str(tmp / "s.db"))
    check(str(POLICIES) in text and str(tmp) in text, "sanity-campaign.yaml: paths not as expected")
    campaign = tmp / "sanity.yaml"
    campaign.write_text(text)
    r = subprocess.run([str(REPO / "tools" / "sanity-eval.sh"), str(campaign), ecosim,
                        "--episodes-per-cell", "2"], capture_output=True, text=True)
    check(r.returncode == 0, f"sanity-eval.sh exited {r.returncode}: {r.stderr}")
    rows = [line for line in r.stdout.splitlines() if re.match(r"\| (level0|mix) \|", line)]
    check(len(rows) == 12, f"sanity-eval.sh: expected 12 cells, found:\n{r.stdout}")
    con = results_views.connect(str(tmp / "s.db"))
    (cid, name), = results_views.campaign_ids(con)
    check(name == "sanity-eval", f"campaign name {name}")
    cells = {(c["environment"], c["policy"]): c for c in results_views.cell_metrics(con, cid)}
    for line in rows:
        f = [x.strip() for x in line.strip("|").split("|")]
        c = cells[(f[0], f[1])]
        want = f"[{c['collision_rate_lo_pct']:.1f}, {c['collision_rate_hi_pct']:.1f}]"
        check(f[3] == "2" and f[5] == want, f"sanity-eval.sh row {line}: expected 2 episodes, {want}")


def run_rewards(ecosim, tmp):
    db = tmp / "r.db"
    r = subprocess.run([ecosim, "run", str(HIGHWAY / "scenario.sumocfg"), "--config",
                        str(POLICIES / "level1.train.yaml"), "--ego-policy",
                        str(POLICIES / "level1.policy"), "--episodes", "5", "--episode-steps", "30",
                        "--seed", "7", "--record", "none", "--out", str(db), "--quiet"],
                       capture_output=True, text=True)
    check(r.returncode == 0, f"run --config level1.train.yaml exited {r.returncode}: {r.stderr}")
    con = sqlite3.connect(db)
    rows = con.execute("SELECT reward_r, steps FROM episodes").fetchall()
    n = len(rows)
    ratio = sum(x[0] for x in rows) / sum(x[1] for x in rows)
    mean_t = sum(x[1] for x in rows) / n
    var = sum((x[0] - ratio * x[1]) ** 2 for x in rows) / (n - 1) / (n * mean_t * mean_t)
    (v,) = results_views.run_rewards(results_views.connect(str(db)))
    check(v["episodes"] == n == 5, f"run_rewards: {v['episodes']} episodes")
    check(math.isclose(v["reward_per_step"], ratio, rel_tol=1e-12),
          f"run_rewards: reward_per_step {v['reward_per_step']}, expected {ratio}")
    check(math.isclose(v["reward_per_step_half"], 1.959963984540054 * math.sqrt(var),
                       rel_tol=1e-9), f"run_rewards: half width {v['reward_per_step_half']}")
    check(v["policy"] == str(POLICIES / "level1.policy"), f"run_rewards: policy {v['policy']}")


def training_runs():
    con = results_views.connect(str(POLICIES / "level1.train.db"))
    runs = results_views.runs_with_file(con, "training", "level1-E0-seed101.train.yaml")
    check(runs == [1], f"runs_with_file: {runs}")
    last = results_views.last_training_block(con, runs[0])
    check(last is not None and last["episodes_end"] == 50000, "last_training_block")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ecosim", required=True)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        sanity_eval(a.ecosim, pathlib.Path(d))
        run_rewards(a.ecosim, pathlib.Path(d))
    training_runs()
    print("tools_check: sanity-eval.sh, run_rewards and results_views agree")


if __name__ == "__main__":
    main()
