#!/usr/bin/python3
"""The table of the learner-settings study (tools/learner-study.sh): for each setting and seed,
the final average reward Rbar (the objective), and, for information only, the last block's mean
reward per step (what the policy of the end of training earns) and collision rate, the visit-weighted entropy and the share of visits in kept states; then per
setting the mean and standard deviation of the final Rbar over the seeds that finished.
The level-1 training shipped before issue 18 (its curves in policies/study/shipped-before-world18.db,
its policy policies/study/level1-S0-seed101.policy) is setting S0, seed 101; the level-1 training
of policies/eps-0.2 (policies/eps-0.2/training-curves.db) is setting E0, seed 101.

  tools/study_table.py [STUDY_DIR]    (default policies/study)
"""
import glob
import os
import re
import statistics
import sys

from report import results_views  # tools/report, beside this script

SETTINGS = {
    "S0": "off / visited / tried (shipped)",
    "S1": "on / visited / tried",
    "S2": "off / all / tried",
    "S3": "on / visited / all",
    "E0": "off / visited / tried, eps 0.2",
    "E1": "on / visited / tried, eps 0.2",
    "G0": "off / visited / tried, eps 0.2, tau 1e5",
    "G1": "on / visited / tried, eps 0.2, tau 1e5",
}


def last_block(db, training_file=None):
    """(episodes_end, average_reward, mean_reward, collision_rate, visit_entropy,
    kept_visit_share) of the last block of the first training run in db, or of the first run that
    read `training_file` (run_files, role 'training'); None if there is none."""
    if not os.path.exists(db):  # study outputs are not in git (policies/README.md): make them first
        return None
    con = results_views.connect(db)
    run_id = None
    if training_file:
        runs = results_views.runs_with_file(con, "training", training_file)
        if not runs:
            return None
        run_id = runs[0]
    b = results_views.last_training_block(con, run_id)
    return None if b is None else (b["episodes_end"], b["average_reward"], b["mean_reward"],
                                   b["collision_rate"], b["visit_entropy"], b["kept_visit_share"])


def frozen_rewards(db="results/policy-reward/policies-level1.db"):
    """Mean R per step of each frozen policy file in its training traffic (the run_rewards view),
    from `tools/policy-reward.sh policies/level1.train.yaml 1000 P...` (absent: no column
    values)."""
    if not os.path.exists(db):
        return {}
    try:
        rows = results_views.run_rewards(results_views.connect(db))
    except results_views.ViewsError as e:
        sys.exit(f"study_table: {db}: {e}")
    return {os.path.relpath(r["policy"]): r["reward_per_step"] for r in rows}


def main():
    d = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else "policies/study"
    # Paths below are the repository's: run from its top wherever called from.
    os.chdir(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    frozen = frozen_rewards()
    rows = []
    shipped = last_block("policies/study/shipped-before-world18.db", "level1.train.yaml")
    if shipped:
        rows.append(("S0", 101, shipped, "policies/study/level1-S0-seed101.policy"))
    eps02 = "policies/eps-0.2/training-curves.db"
    if os.path.exists(eps02):
        r = last_block(eps02, "level1.train.yaml")
        if r:
            rows.append(("E0", 101, r, "policies/eps-0.2/level1.policy"))
    for db in sorted(glob.glob(os.path.join(d, "level1-[SEG]*-seed*.db"))):
        m = re.search(r"level1-([SEG]\d)-seed(\d+)\.db$", db)
        r = last_block(db)
        if m and r:
            rows.append((m.group(1), int(m.group(2)), r, db[:-3] + ".policy"))
    print("| setting (correction / policy step / greedy set) | seed | episodes | final Rbar | "
          "mean R, last block | collision rate, last block | entropy by visits | visits in kept states | "
          "frozen policy: R per step |")
    print("|---|---|---|---|---|---|---|---|---|")
    order = list(SETTINGS)
    for s, seed, (ep, rbar, last_r, coll, ve, kept), policy in sorted(
            rows, key=lambda x: (order.index(x[0]), x[1])):
        ve_t = "-" if ve is None else f"{ve:.3f}"
        kept_t = "-" if kept is None else f"{100 * kept:.1f} %"
        fr = frozen.get(os.path.relpath(policy))
        fr_t = "-" if fr is None or ep != 50000 else f"{fr:.2f}"
        print(f"| {s}: {SETTINGS[s]} | {seed} | {ep} | {rbar:.2f} | {last_r:.2f} | {100 * coll:.1f} % | {ve_t} | {kept_t} | {fr_t} |")
    print("\n| setting | seeds finished (50,000 episodes) | mean final Rbar | sd | "
          "mean of last-block mean R | sd | mean frozen R per step | sd |")
    print("|---|---|---|---|---|---|---|---|")
    for s in SETTINGS:
        done = [(r, p) for x, _, r, p in rows if x == s and r[0] == 50000]
        if done:
            cells = []
            fro = [frozen[os.path.relpath(p)] for _, p in done if os.path.relpath(p) in frozen]
            for vals in ([r[1] for r, _ in done], [r[2] for r, _ in done], fro):
                if not vals:
                    cells.append("- | -")
                    continue
                sd = statistics.stdev(vals) if len(vals) > 1 else float("nan")
                cells.append(f"{statistics.mean(vals):.2f} | {sd:.2f}")
            print(f"| {s} | {len(done)} | {' | '.join(cells)} |")


if __name__ == "__main__":
    main()
