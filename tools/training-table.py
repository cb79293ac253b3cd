#!/usr/bin/python3
"""One Markdown row per training, from its learning curves (the .db `ecosim train` wrote) and its
log beside it (NAME.log): learner steps, final Rbar, the mean reward per step over ten blocks for
blocks 61-70 / 71-80 / 81-90 / 91-100 (does it still rise?), the last block's collision rate and
policy entropy, and the kept states. The table of docs/world.md, part 4.

    tools/training-table.py CURVES.db...
"""
import re
import sqlite3
import sys


def row(db):
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    rows = con.execute("SELECT block, steps_total, average_reward, mean_reward, collision_rate, "
                       "entropy FROM training_blocks ORDER BY block").fetchall()
    if not rows:
        sys.exit(f"training-table: {db}: no training blocks")
    last = rows[-1]
    means = []
    for lo in (60, 70, 80, 90):
        v = [r[3] for r in rows if lo <= r[0] < lo + 10]
        means.append(f"{sum(v) / len(v):.2f}" if v else "-")
    log = db[:-3] + ".log"
    try:
        kept = re.search(r"(\d+) kept", open(log).read()).group(1)
    except (OSError, AttributeError):
        kept = "-"
    name = db.split("/")[-1][:-3]
    return (f"| {name} | {last[1]:,} | {last[2]:.2f} | {' / '.join(means)} | "
            f"{100 * last[4]:.1f} % | {last[5]:.3f} | {kept} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__.split("\n\n")[1].strip())
    for db in sys.argv[1:]:
        print(row(db))
