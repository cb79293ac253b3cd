#!/usr/bin/python3
"""The DQN against the campaign's policies on the same episodes (README.md here).

    /usr/bin/python3 examples/dqn/table.py results/dqn-compare.db [--driver dqn-...] [--per-density]

Reads the campaign's cells (campaign_cells) and the DQN's episodes (episodes.policy =
"python:<driver>"), pairs them by (n_c, episode), checks that each pair started alike (SOC at the
start, the cars' levels, the traffic), and prints markdown: per policy and band of n_c the
collision rate with Wilson's 95 % interval, MPGe, speed and lane changes per episode with normal
95 % half-widths, and the share of steps whose motor demand exceeded T_mgMax (docs/powertrain.md,
"What saturation lets a learned policy do": the battery pays for the saturated torque only); then
the paired differences of the DQN against each policy.

MPGe two ways: the mean of the episodes' MPGe, over the episodes where it is defined (E_batt > 0
at the end; an ego that slows down from its start speed recovers energy and may end below 0),
with how many were not; and the MPGe of the totals, sum(distance) / sum(E_batt) (cell_metrics'
mpge_total), with a delta-method 95 % interval over episodes, which every episode counts in.
"""
import argparse
import math
import sqlite3
import sys
from collections import defaultdict

import ecosim

Z = 1.959963984540054
BANDS = [("0-10", 0, 10), ("11-20", 11, 20), ("21-30", 21, 30), ("0-30", 0, 30)]


def fail(msg):
    print(f"table.py: {msg}", file=sys.stderr)
    sys.exit(2)


def mean_half(xs):
    xs = [x for x in xs if x is not None]
    n = len(xs)
    if n == 0:
        return (math.nan, math.nan, 0)
    m = sum(xs) / n
    if n < 2:
        return (m, math.nan, n)
    var = sum((x - m) ** 2 for x in xs) / (n - 1)
    return (m, Z * math.sqrt(var / n), n)


COLUMNS = ("hit", "mpge", "speed", "lane_changes", "distance", "energy", "steps", "saturated",
           "soc_start", "levels", "traffic")
SELECT = ("e.cars, e.episode, e.collision_step IS NOT NULL, e.mpge, e.mean_speed_mps, "
          "e.ego_lane_changes, e.distance_m, e.energy_j, e.steps, e.diag_motor_torque_saturated, "
          "e.soc_start_pct, "
          "e.cars_level0 || '/' || e.cars_level1 || '/' || e.cars_level2, e.traffic")
MPGE_PER_M_PER_J = 33.705 * 3.6e6 / 1609.344  # MPGe = this * distance (m) / energy (J)


def ratio_terms(rows):
    """MPGe of the totals and each episode's term of its delta-method linearisation,
    (d_i - r e_i) / mean(e), whose mean is 0 and whose variance / n is the ratio's."""
    n = len(rows)
    dist, energy = sum(x["distance"] for x in rows), sum(x["energy"] for x in rows)
    if n == 0 or energy <= 0:
        return math.nan, []
    r = dist / energy
    e_mean = energy / n
    return MPGE_PER_M_PER_J * r, [MPGE_PER_M_PER_J * (x["distance"] - r * x["energy"]) / e_mean for x in rows]


def wh_per_km(rows):
    """Battery energy per distance of the totals, Wh/km: defined (and negative) also where the
    totals regenerate more than they use, where MPGe is not."""
    dist = sum(x["distance"] for x in rows)
    return math.nan if dist <= 0 else sum(x["energy"] for x in rows) / 3600 / (dist / 1000)


def total_mpge(rows):
    m, terms = ratio_terms(rows)
    if not terms or len(terms) < 2:
        return m, math.nan
    return m, mean_half(terms)[1]


def load(path, driver, campaign, environment):
    """The campaign's series in one environment and the driver's episodes, each keyed by
    (n_c, the run's seed, episode): a Python episode pairs only with the cell of its seed."""
    try:
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        campaigns = db.execute("SELECT campaign_id, name FROM campaigns ORDER BY campaign_id").fetchall()
    except sqlite3.Error as e:
        fail(f"{path}: {e} (expected a results database with a campaign)")
    chosen = [i for i, n in campaigns if campaign is None or n == campaign]
    if len(chosen) != 1:
        fail(f"{path}: expected one campaign{'' if campaign is None else ' named ' + campaign}, found "
             f"{[n for _, n in campaigns] or 'none'}; pass --campaign NAME")
    campaign_id = chosen[0]
    cells = db.execute("SELECT DISTINCT policy FROM campaign_cells WHERE campaign_id = ? AND "
                       "environment = ? ORDER BY position", (campaign_id, environment)).fetchall()
    if not cells:
        fail(f"{path}: the campaign has no cells in environment {environment!r}")
    drivers = [p for (p,) in db.execute(
        "SELECT DISTINCT policy FROM episodes WHERE policy LIKE 'python:%' ORDER BY policy")]
    if driver is None:
        if len(drivers) != 1:
            fail(f"{path}: expected one Python driver, found {drivers or 'none'}; pass --driver")
        driver = drivers[0][len("python:"):]
    elif "python:" + driver not in drivers:
        fail(f"{path}: no episodes of driver {driver!r} (found {drivers or 'none'})")
    series = {}
    for (policy,) in cells:
        rows = db.execute(f"SELECT e.run_seed, {SELECT} FROM campaign_cells c JOIN episodes e "
                          "ON e.run_id = c.run_id AND e.episode < c.episodes WHERE c.campaign_id = ? "
                          "AND c.environment = ? AND c.policy = ?",
                          (campaign_id, environment, policy)).fetchall()
        series[policy] = {(r[1], r[0], r[2]): dict(zip(COLUMNS, r[3:])) for r in rows}
    rows = db.execute(f"SELECT e.run_seed, {SELECT} FROM episodes e WHERE e.policy = ?",
                      ("python:" + driver,)).fetchall()
    series["dqn"] = {(r[1], r[0], r[2]): dict(zip(COLUMNS, r[3:])) for r in rows}
    return driver, series


def fmt(m, h, digits=1):
    if math.isnan(m):
        return "-"
    return f"{m:.{digits}f}" + ("" if math.isnan(h) else f" +- {h:.{digits}f}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("db")
    ap.add_argument("--driver", help="the DQN's driver name (default: the one in the database)")
    ap.add_argument("--campaign", help="the campaign's name (default: the database's only one)")
    ap.add_argument("--environment", default="mix", help="the cells' environment (default mix)")
    ap.add_argument("--per-density", action="store_true", help="also a collision-rate row per n_c")
    a = ap.parse_args(argv)
    driver, series = load(a.db, a.driver, a.campaign, a.environment)
    dqn = series["dqn"]
    policies = [p for p in series if p != "dqn"]
    # Only the (n_c, episode) every series has: the comparison is on the same episodes.
    keys = sorted(set(dqn).intersection(*(set(series[p]) for p in policies)))
    if not keys:
        fail(f"{a.db}: the DQN's episodes and the campaign's share no (n_c, episode)")
    for p in policies:
        for key in keys:
            x, y = series[p][key], dqn[key]
            for col in ("soc_start", "levels", "traffic"):
                if x[col] != y[col]:
                    fail(f"{a.db}: n_c = {key[0]}, episode {key[2]}: {p} started with {col} {x[col]!r}, "
                         f"the DQN with {y[col]!r}; not the same episodes")
    order = ["dqn"] + policies
    names = {"dqn": f"DQN ({driver})"}
    print(f"{len(keys)} paired episodes (n_c, episode); every pair started alike "
          f"(SOC, the cars' levels, the traffic).\n")
    print("| policy | n_c | episodes | collision rate % [95 %] | MPGe, mean of episodes (undefined) "
          "| MPGe of the totals | Wh/km of the totals | speed m/s | lane changes / episode "
          "| motor-saturated steps % |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for band, lo, hi in BANDS:
        for p in order:
            rows = [series[p][k] for k in keys if lo <= k[0] <= hi]
            r, rlo, rhi = ecosim.stats.wilson(sum(x["hit"] for x in rows), len(rows))
            mpge = mean_half([x["mpge"] for x in rows])
            speed = mean_half([x["speed"] for x in rows])
            lc = mean_half([x["lane_changes"] for x in rows])
            print(f"| {names.get(p, p)} | {band} | {len(rows)} | {r:.1f} [{rlo:.1f}, {rhi:.1f}] | "
                  f"{fmt(*mpge[:2])} ({len(rows) - mpge[2]}) | {fmt(*total_mpge(rows))} | "
                  f"{fmt(wh_per_km(rows), math.nan)} | "
                  f"{fmt(*speed[:2], 2)} | {fmt(*lc[:2], 2)} | "
                  f"{100 * sum(x['saturated'] for x in rows) / max(1, sum(x['steps'] for x in rows)):.1f} |")
    print("\nPaired differences, DQN minus each policy, on the same episodes (mean +- 95 % half-width;"
          " the mean of MPGe over the episodes where both are defined; MPGe of the totals with the"
          " paired delta-method interval):\n")
    print("| against | n_c | collision rate (points) | MPGe, mean of episodes | MPGe of the totals "
          "| speed m/s | lane changes |")
    print("|---|---|---|---|---|---|---|")
    for band, lo, hi in BANDS:
        for p in policies:
            ks = [k for k in keys if lo <= k[0] <= hi]
            d = {col: mean_half([None if dqn[k][col] is None or series[p][k][col] is None
                                 else float(dqn[k][col]) - float(series[p][k][col]) for k in ks])
                 for col in ("hit", "mpge", "speed", "lane_changes")}
            m_dqn, t_dqn = ratio_terms([dqn[k] for k in ks])
            m_p, t_p = ratio_terms([series[p][k] for k in ks])
            paired = (m_dqn - m_p, mean_half([a - b for a, b in zip(t_dqn, t_p)])[1]
                      if t_dqn and t_p else math.nan)
            print(f"| {p} | {band} | {fmt(100 * d['hit'][0], 100 * d['hit'][1])} | {fmt(*d['mpge'][:2])} | "
                  f"{fmt(*paired)} | {fmt(*d['speed'][:2], 2)} | {fmt(*d['lane_changes'][:2], 2)} |")
    if a.per_density:
        print("\nCollision rate % per n_c:\n")
        print("| n_c | " + " | ".join(names.get(p, p) for p in order) + " |")
        print("|---" * (len(order) + 1) + "|")
        for n in sorted({k[0] for k in keys}):
            cells = []
            for p in order:
                rows = [series[p][k] for k in keys if k[0] == n]
                rate = ecosim.stats.wilson(sum(x["hit"] for x in rows), len(rows))[0]
                cells.append(f"{rate:.1f}")
            print(f"| {n} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
