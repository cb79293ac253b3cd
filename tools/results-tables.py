#!/usr/bin/python3
"""The tables of docs/results/README.md from an evaluation database (the cell_metrics view of
`ecosim eval`; nothing is recomputed here but sums over cells):

  tools/results-tables.py RESULTS.db [--campaign NAME] [--cars 0,10,20,30]

1. key numbers per policy and traffic at the chosen densities: collision rate with its 95 %
   Wilson interval, the same w/ filter, lane changes, MPGe (mean over episodes; over the episodes
   without an ego collision), speed, and the energy columns of issue 18 (episodes with MPGe
   undefined, total distance over total energy, the same kinetic-energy corrected);
2. the targets of issue 18;
3. the safety add-on against the plain policy vs the mix (issue 20), over all densities (its cost
   in MPGe per density is in the report's add-on table).
"""
import argparse
import sqlite3
import sys

from report import results_views  # tools/report, beside this script

LABEL = {"av_with_e": "AV w/ e", "av_without_e": "AV w/o e", "fsm": "FSM", "level0": "level-0",
         "level1": "level-1", "level2": "level-2", "av_with_e+addon": "AV w/ e + add-on",
         "level1+addon": "level-1 + add-on"}
TARGETS = [("level1", "level0", 25, 3.0), ("av_with_e", "mix", 30, 10.0),
           ("level0", "mix", 30, 5.0)]


def fmt(v, spec=".1f"):
    return "-" if v is None else format(v, spec)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("db")
    ap.add_argument("--campaign")
    ap.add_argument("--cars", default="0,10,20,30")
    a = ap.parse_args(argv)
    try:
        con = results_views.connect(a.db)
        rows = results_views.campaign_ids(con, a.campaign)
    except results_views.ViewsError as e:
        sys.exit(str(e))
    except sqlite3.DatabaseError as e:
        sys.exit(f"{a.db}: expected an ecosim results database ({e})")
    if not rows:
        sys.exit(f"{a.db}: no campaign" + (f" named {a.campaign}" if a.campaign else ""))
    cid = rows[-1][0]
    cars = [int(c) for c in a.cars.split(",")]
    cm = {(r["policy"], r["environment"], r["cars"]): r
          for r in results_views.cell_metrics(con, cid)}
    order = [p for p in LABEL if any(k[0] == p for k in cm)]
    envs = [e for e in ["mix", "level0", "level1"] if any(k[1] == e for k in cm)]

    print("| policy | traffic | n_c | episodes | collision % (95 %) | w/ filter | lane changes | "
          "MPGe (clean) | speed m/s | MPGe undefined | total distance / energy | KE corrected |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for env in envs:
        for p in order:
            for n in cars:
                r = cm.get((p, env, n))
                if r is None or r["episodes"] == 0:
                    continue
                print(f"| {LABEL[p]} | {env} | {n} | {r['episodes']} | "
                      f"{r['collision_rate_pct']:.1f} [{r['collision_rate_lo_pct']:.1f}, "
                      f"{r['collision_rate_hi_pct']:.1f}] | {r['collision_rate_filtered_pct']:.1f} | "
                      f"{r['lane_changes']:.2f} | {fmt(r['mpge'])} ({fmt(r['mpge_clean'])}) | "
                      f"{r['mean_speed_mps']:.2f} | {r['mpge_undefined_episodes']} | "
                      f"{fmt(r['mpge_total'])} | {fmt(r['mpge_ke_corrected'])} |")

    print("\n| target (issue 18) | n_c | episodes | collision % (95 %) | bound | met |")
    print("|---|---|---|---|---|---|")
    for p, env, n, bound in TARGETS:
        r = cm.get((p, env, n))
        if r is None or r["episodes"] == 0:
            print(f"| {LABEL[p]} vs {env} | {n} | 0 | - | <= {bound:g} % | not measured |")
            continue
        met = "yes" if r["collision_rate_pct"] <= bound else "no"
        print(f"| {LABEL[p]} vs {env} | {n} | {r['episodes']} | {r['collision_rate_pct']:.1f} "
              f"[{r['collision_rate_lo_pct']:.1f}, {r['collision_rate_hi_pct']:.1f}] | "
              f"<= {bound:g} % | {met} |")

    addon = [p for p in order if p.endswith("+addon")]
    if addon:
        print("\n| vs the mix, n_c = 0..30 | episodes | collisions | collision % | w/ filter % | "
              "add-on aborts | lane changes / ep | speed m/s |")
        print("|---|---|---|---|---|---|---|---|")
        for p in [q for a_ in addon for q in (a_[:-len("+addon")], a_)]:
            n, coll, filt, aborts, lc, sp = results_views.cell_totals(con, cid, p, "mix")
            if not n:
                continue
            print(f"| {LABEL[p]} | {n} | {coll} | {100 * coll / n:.2f} | {100 * filt / n:.2f} | "
                  f"{aborts} | {lc / n:.2f} | {sp / n:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
