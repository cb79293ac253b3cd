#!/usr/bin/python3
"""Learning curves of the shipped policies: reads the training_blocks table of the curves databases
(default policies/*.train.db, one per shipped policy, as `ecosim train policies/NAME.train.yaml`
writes them), draws docs/training-curves.png and writes the table docs/training-curves.md. Uses
the newest training run of each policy name (a later database wins for a name in two).

    tools/plot_training.py [--db FILE...] [--png FILE] [--md FILE]
"""
import argparse
import os
import re
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ORDER = ["level1", "level2", "av_with_e", "av_without_e"]
SHIPPED = [p for p in (f"policies/{n}.train.db" for n in ["level1", "level2", "av_with_e",
                                                          "av_without_e"]) if os.path.exists(p)]
LABEL = {"level1": "level-1", "level2": "level-2", "av_with_e": "AV w/ e", "av_without_e": "AV w/o e"}


def load(dbs):
    curves = {}
    for db in dbs:
        curves.update(load_one(db))
    return curves


def load_one(db):
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    runs = {}
    for run_id, text, cmd, started, finished in con.execute(
            "SELECT run_id, config_text, command_line, started_at, finished_at FROM runs "
            "WHERE kind = 'train' ORDER BY run_id"):
        m = re.search(r"^training:\n  name: (\S+)", text, re.M)
        if m:
            runs[m.group(1)] = (run_id, cmd, started, finished)
    curves = {}
    # Databases of results schema 1 have no visit-weighted entropy nor kept share: NULL there.
    cols = {r[1] for r in con.execute("PRAGMA table_info(training_blocks)")}
    extra = ("visit_entropy, kept_visit_share" if "visit_entropy" in cols else "NULL, NULL")
    for name, (run_id, cmd, started, finished) in runs.items():
        rows = con.execute(
            "SELECT episodes_end, steps_total, mean_reward, average_reward, collision_rate, "
            "mean_lane_changes, mean_speed_mps, entropy, states_visited, " + extra +
            " FROM training_blocks WHERE run_id = ? ORDER BY block", (run_id,)).fetchall()
        curves[name] = dict(rows=rows, cmd=cmd, started=started, finished=finished)
    return curves


def plot(curves, png, db):
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), constrained_layout=True)
    panels = [(3, "average reward Rbar (Fig. 1.3)"), (2, "mean reward per step, per block"),
              (4, "ego collision rate per block"),
              (9, "policy entropy (nats): weighted by visits; dashed: mean over observations")]
    for ax, (col, title) in zip(axes.flat, panels):
        for name in ORDER:
            if name in curves:
                rows = curves[name]["rows"]
                ys = [r[col] for r in rows]
                if col == 9:  # the mean over observations misleads alone (rare ones count as much)
                    line = ax.plot([r[0] for r in rows], [r[7] for r in rows], "--", alpha=0.6)
                    if all(y is None for y in ys):
                        continue
                    ax.plot([r[0] for r in rows], ys, label=LABEL[name], color=line[0].get_color())
                else:
                    ax.plot([r[0] for r in rows], ys, label=LABEL[name])
        ax.set_title(title)
        ax.set_xlabel("training episodes")
        ax.grid(True, alpha=0.3)
    axes.flat[0].legend()
    fig.suptitle(f"ecosim training (tools/plot_training.py on {', '.join(db)})")
    fig.savefig(png, dpi=100)


def table(curves, md, db, png):
    shipped = db == SHIPPED
    title = "the shipped policies" if shipped else "the policies of " + ", ".join(f"`{d}`" for d in db)
    out = [f"# Learning curves of {title}", "",
           "Written by `tools/plot_training.py` from " + ", ".join(f"`{d}`" for d in db) + " (table",
           f"`training_blocks`); the plot is `{os.path.basename(png)}`. One row per tenth of training.", ""]
    for name in ORDER:
        if name not in curves:
            continue
        c = curves[name]
        rows = c["rows"]
        out += [f"## {LABEL[name]}", "", f"Command: `{c['cmd']}` (started {c['started']}, finished {c['finished']})", "",
                "| episodes | learner steps | Rbar | mean reward / step (block) | collision rate (block) | lane changes / ep | speed m/s | entropy (mean over observations) | entropy (by visits) | visits in kept states | observations seen |",
                "|---|---|---|---|---|---|---|---|---|---|---|"]
        step = max(1, len(rows) // 10)
        picked = rows[step - 1::step]
        if rows and picked[-1] != rows[-1]:
            picked.append(rows[-1])
        for r in picked:
            ve = "-" if r[9] is None else f"{r[9]:.3f}"
            kept = "-" if r[10] is None else f"{100 * r[10]:.1f} %"
            out.append(f"| {r[0]} | {r[1]} | {r[3]:.3f} | {r[2]:.3f} | {100 * r[4]:.1f} % | {r[5]:.2f} | {r[6]:.2f} | {r[7]:.3f} | {ve} | {kept} | {r[8]} |")
        out.append("")
    with open(md, "w") as f:
        f.write("\n".join(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--db", nargs="+", default=SHIPPED)
    ap.add_argument("--png", default="docs/training-curves.png")
    ap.add_argument("--md", default="docs/training-curves.md")
    a = ap.parse_args()
    curves = load(a.db)
    if not curves:
        sys.exit(f"{', '.join(a.db) or 'policies/*.train.db'}: no training runs found")
    plot(curves, a.png, a.db)
    table(curves, a.md, a.db, a.png)
    print(f"wrote {a.png} and {a.md} ({', '.join(n for n in ORDER if n in curves)})")


if __name__ == "__main__":
    main()
