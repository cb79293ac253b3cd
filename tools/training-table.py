#!/usr/bin/python3
"""One Markdown row per training, from its learning curves (the .db `ecosim train` wrote) and its
log beside it (NAME.log): learner steps, final Rbar, the mean reward per step over ten blocks for
blocks 61-70 / 71-80 / 81-90 / 91-100 (does it still rise?), the last block's collision rate and
policy entropy, and the kept states. The table of docs/world.md, part 4.

    tools/training-table.py CURVES.db...
"""
import re
import sys

from report import results_views  # tools/report, beside this script


def row(db):
    try:
        con = results_views.connect(db)
    except results_views.ViewsError as e:
        sys.exit(f"training-table: {e}")
    # The curve of the database's last training run (the only one in a NAME.db of `ecosim train`).
    runs = results_views.training_run_ids(con)
    rows = results_views.training_blocks(con, runs[-1]) if runs else []
    if not rows:
        sys.exit(f"training-table: {db}: no training blocks")
    last = rows[-1]
    means = []
    for lo in (60, 70, 80, 90):
        v = [r["mean_reward"] for r in rows if lo <= r["block"] < lo + 10]
        means.append(f"{sum(v) / len(v):.2f}" if v else "-")
    log = db[:-3] + ".log"
    try:
        kept = re.search(r"(\d+) kept", open(log).read()).group(1)
    except (OSError, AttributeError):
        kept = "-"
    name = db.split("/")[-1][:-3]
    return (f"| {name} | {last['steps_total']:,} | {last['average_reward']:.2f} | "
            f"{' / '.join(means)} | {100 * last['collision_rate']:.1f} % | {last['entropy']:.3f} | "
            f"{kept} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__.split("\n\n")[1].strip())
    for db in sys.argv[1:]:
        print(row(db))
