#!/usr/bin/python3
"""Compares two results databases table for table, minus run ids, timestamps, command lines, the database's
own path (in the runs' configuration text; the identities compared leave it out): the episodes, their per-step rows, collisions and fleet energy (keyed by campaign cell, or
by run seed for `run`), the campaigns' cells and the cell_metrics view. Exit 1 on a difference.

    compare_results.py A.db B.db
"""
import sqlite3
import sys

TABLES = {"episodes": "episode", "vehicle_steps": "episode, step, vehicle",
          "ego_steps": "episode, step", "collisions": "episode, step, vehicle_a, vehicle_b",
          "fleet_energy": "episode, fleet", "fleet_cars": "episode, vehicle"}


def run_keys(con):
    """run_id -> a key that does not depend on the order runs were created in."""
    keys = {r: f"seed {s}" for r, s in con.execute("SELECT run_id, seed FROM runs")}
    if con.execute("SELECT count(*) FROM sqlite_master WHERE name = 'campaign_cells'").fetchone()[0]:
        for r, p, e, c in con.execute("SELECT run_id, policy, environment, cars FROM campaign_cells"):
            keys[r] = f"{p}/{e}/{c}"
    return keys


def dump(db):
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    keys = run_keys(con)
    out = {}
    for t, order in TABLES.items():
        cols = [r[1] for r in con.execute(f"PRAGMA table_info({t})") if r[1] != "run_id"]
        rows = con.execute(f"SELECT run_id, {', '.join(cols)} FROM {t} ORDER BY run_id, {order}")
        out[t] = sorted((keys[r[0]],) + tuple(r[1:]) for r in rows)
    for t, q in [("runs", "SELECT kind, run_key, seed, finished_at IS NULL FROM runs"),
                 ("cell_metrics", "SELECT * FROM cell_metrics"),
                 ("cell_fleet", "SELECT * FROM cell_fleet"),
                 ("campaign_cells", "SELECT position, policy, environment, cars, episodes "
                                    "FROM campaign_cells")]:
        try:
            out[t] = sorted(con.execute(q).fetchall(), key=repr)
        except sqlite3.OperationalError:
            out[t] = []
    return out


def main():
    a, b = dump(sys.argv[1]), dump(sys.argv[2])
    for t in a:
        if a[t] != b[t]:
            print(f"compare_results: {t} differs between {sys.argv[1]} ({len(a[t])} rows) and "
                  f"{sys.argv[2]} ({len(b[t])} rows)", file=sys.stderr)
            sys.exit(1)
    print(f"compare_results: identical ({', '.join(f'{t} {len(v)}' for t, v in a.items())})")


if __name__ == "__main__":
    main()
