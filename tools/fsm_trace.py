#!/usr/bin/python3
"""The FSM ego's collisions step by step (issue 32): for every ego collision of a run whose ego is
the FSM, what the FSM evaluated at the decisions of the last steps before it (results table
fsm_steps: the mode before and after each transition, p1-p6, the front-centre gap, the adaptive
cruise's accelerations and the one it wanted before any bound), what it reached (ego_steps), and
where the other car was (vehicle_steps); then each collision's mechanism, by the rules printed
with the summary, and the counts.

Needs a run recorded with --record all (results schema 10) with --ego-policy fsm, for example:

  build/release/ecosim run sumo_scenarios/highway3/scenario.sumocfg \\
    --config sumo_scenarios/highway3/eval-vs-mix.yaml --ego-policy fsm --cars 30 \\
    --episodes 800 --seed 4242 --record all --out /tmp/fsm.db
  tools/fsm_trace.py /tmp/fsm.db [--run N] [--steps K] [--markdown]
"""
import argparse
import collections
import sqlite3
import sys

ACTIONS = ["maintain", "accelerate", "decelerate", "hard accelerate", "hard decelerate",
           "move left", "move right"]
FLAGS = ["p1", "p2", "p3l", "p3r", "p4l", "p4c", "p4r", "p5", "p6l", "p6r"]


def ring_gap(other_s, ego_s, circumference, length):
    """The other car's bumper gap to the ego along the ring: positive ahead of it, negative behind
    it (minus the gap), 0 when they overlap."""
    d = (other_s - ego_s) % circumference
    if d > circumference / 2:
        d -= circumference
    return d - length if d >= length else d + length if d <= -length else 0.0


def mechanism(c, fatal, other_change_steps_ago, clamp, ego_changed, other_changed):
    """One collision's mechanism, from its anatomy, the FSM's view at the fatal decision and who
    changed lane in the steps shown before it."""
    mover, kind, rear = c["mover"], c["kind"], c["rear_end"]
    if mover in ("other", "both") and kind != "rear_end":
        who = "cut-in" if mover == "other" else "cut-in while the FSM also changed lane"
        if other_change_steps_ago == 0:
            return f"{who}, first step: the car was centred in its own lane at the decision"
        if fatal["d_fc_m"] is not None and fatal["a_wanted_mps2"] < -clamp:
            return f"{who}, second step: seen as front car, braking wanted beyond -{clamp:g} m/s^2"
        return f"{who}, second step: seen as front car, braking within the bound"
    if kind == "rear_end" and rear == "struck_from_behind":
        return "struck from behind in its lane (the follower closed without braking enough)"
    if kind == "rear_end" and rear == "struck_ahead" and ego_changed and other_changed:
        return "ran into the car ahead, both having just changed into the same lane"
    if kind == "rear_end" and rear == "struck_ahead" and ego_changed:
        return "ran into the car ahead just after its own lane change"
    if kind == "rear_end" and rear == "struck_ahead" and other_changed:
        return "ran into a car that had just cut in"
    if kind == "rear_end" and rear == "struck_ahead":
        if fatal["a_wanted_mps2"] < -clamp:
            return f"ran into the car ahead, braking wanted beyond -{clamp:g} m/s^2"
        return "ran into the car ahead, braking within the bound"
    if mover == "ego":
        return "the FSM's own lane change"
    return f"other ({mover}, {kind})"


def spec_transition(r):
    """The mode after a decision by spec section 4's transitions, read from its text (not from
    fsm_controller.cpp), for --check; with [chosen] P -> A at a lane centre (docs/fsm.md)."""
    m = r["mode_before"]
    to_l = not r["p2"] and r["p3l"] and r["p4l"] and r["p4c"] and r["p6l"]
    to_r = not r["p2"] and r["p3r"] and r["p4r"] and r["p4c"] and r["p6r"]
    if m == "A":
        return "C" if r["p2"] else "L" if to_l else "R" if to_r else "A"
    if m == "C":
        return "A" if r["p1"] else "C"
    if m in ("L", "R"):
        room = r["p6l"] if m == "L" else r["p6r"]
        return "A" if r["p5"] else m if room else "P"
    if r["p5"]:
        return "A"
    return "R" if r["p6r"] else "L" if r["p6l"] else "P"


def check(con, run):
    """Every recorded decision against spec_transition, and how often its choices were open."""
    rows = con.execute("SELECT * FROM fsm_steps WHERE run_id = ?", (run,)).fetchall()
    bad = [r for r in rows if spec_transition(r) != r["mode"]]
    both = sum(1 for r in rows if r["mode_before"] == "A" and not r["p2"] and r["p3l"] and
               r["p4l"] and r["p4c"] and r["p6l"] and r["p3r"] and r["p4r"] and r["p6r"])
    print(f"--check: {len(rows)} decisions, {len(bad)} whose mode differs from spec section 4's "
          f"transitions; {both} in A where both A->L and A->R held (the controller takes L)")
    for r in bad[:10]:
        print(f"  episode {r['episode']} step {r['step']}: {r['mode_before']} -> {r['mode']}, "
              f"the spec gives {spec_transition(r)}")
    return not bad


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("db")
    ap.add_argument("--run", type=int, help="run id (default: the run with the most FSM episodes)")
    ap.add_argument("--steps", type=int, default=3, help="decisions shown before each collision")
    ap.add_argument("--circumference", type=float, default=2100.0,
                    help="the ring's, m (default: the shipped highway3)")
    ap.add_argument("--length", type=float, default=6.0, help="vehicle length, m")
    ap.add_argument("--clamp", type=float, default=5.0,
                    help="the bound on the FSM's acceleration, m/s^2 (kinematics.hard_accel)")
    ap.add_argument("--markdown", action="store_true", help="a table per collision, for docs")
    ap.add_argument("--check", action="store_true",
                    help="also check every decision's transition against spec section 4 "
                    "(exit status 1 if any differs)")
    a = ap.parse_args()
    con = sqlite3.connect(f"file:{a.db}?mode=ro", uri=True)
    con.row_factory = sqlite3.Row
    try:
        con.execute("SELECT 1 FROM fsm_steps LIMIT 1")
    except sqlite3.Error:
        sys.exit(f"fsm_trace: {a.db}: no table fsm_steps (results schema 10 is needed)")
    run = a.run
    if run is None:
        row = con.execute("SELECT run_id FROM episodes WHERE policy = 'fsm' GROUP BY run_id "
                          "ORDER BY count(*) DESC LIMIT 1").fetchone()
        if row is None:
            sys.exit(f"fsm_trace: {a.db}: no episodes with the FSM ego")
        run = row[0]
    episodes = con.execute("SELECT count(*) FROM episodes WHERE run_id = ? AND policy = 'fsm' "
                           "AND steps_recorded = 1", (run,)).fetchone()[0]
    if episodes == 0:
        sys.exit(f"fsm_trace: {a.db}: run {run} has no recorded FSM episodes (--record all)")
    collisions = con.execute(
        "SELECT c.* FROM collisions c JOIN episodes e USING (run_id, episode) WHERE c.run_id = ? "
        "AND c.vehicle_a = 0 AND e.policy = 'fsm' ORDER BY episode, step", (run,)).fetchall()
    print(f"run {run}: {episodes} recorded FSM episodes, {len(collisions)} ego collisions\n")
    counts = collections.Counter()
    for c in collisions:
        ep, t, other = c["episode"], c["step"], c["vehicle_b"]
        fsm = {r["step"]: r for r in con.execute(
            "SELECT * FROM fsm_steps WHERE run_id = ? AND episode = ? AND step BETWEEN ? AND ?",
            (run, ep, t - a.steps + 1, t))}
        ego = {r["step"]: r for r in con.execute(
            "SELECT step, speed_mps, commanded_speed_mps, accel_mps2 FROM ego_steps WHERE "
            "run_id = ? AND episode = ? AND step BETWEEN ? AND ?",
            (run, ep, t - a.steps + 1, t))}
        states = collections.defaultdict(dict)
        for r in con.execute(
                "SELECT step, vehicle, lane, ring_pos_m, speed_mps, action FROM vehicle_steps "
                "WHERE run_id = ? AND episode = ? AND vehicle IN (0, ?) AND step BETWEEN ? AND ?",
                (run, ep, other, t - a.steps, t)):
            states[r["step"]][r["vehicle"]] = r
        fatal = fsm.get(t)
        if fatal is None:
            sys.exit(f"fsm_trace: {a.db}: episode {ep} has no fsm_steps row for step {t}")
        other_ago = t - c["change_step"] if c["change_of"] == "other" else None

        def changed(v):
            lanes = [states[k][v]["lane"] for k in sorted(states) if v in states[k]]
            return any(x != y for x, y in zip(lanes, lanes[1:]))

        why = mechanism(c, fatal, other_ago, a.clamp, changed(0), changed(other))
        counts[why] += 1
        head = (f"episode {ep}, step {t}: {c['kind']} with car {other} (level {c['other_level']}), "
                f"mover {c['mover']}" + (f", {c['rear_end']}" if c["rear_end"] else "") +
                (f", its change started {other_ago} step(s) before" if other_ago is not None
                 else ""))
        print(("### " if a.markdown else "") + head)
        print(f"mechanism: {why}\n")
        if a.markdown:
            print("| step | ego lane, speed (m/s) | other: lane, bumper gap (m; - behind), speed | "
                  "other's action | mode | conditions true | d_fc (m) | a_acc | a_wanted | "
                  "commanded -> reached |")
            print("|---|---|---|---|---|---|---|---|---|---|")
        for k in range(t - a.steps + 1, t + 1):
            f, e = fsm.get(k), ego.get(k)
            s0 = states.get(k - 1, {})
            s1 = states.get(k, {})
            if f is None or e is None or 0 not in s0 or other not in s0:
                continue
            me, o = s0[0], s0[other]
            acted = s1.get(other)
            act = "-" if acted is None or acted["action"] is None else ACTIONS[acted["action"]]
            gap = ring_gap(o["ring_pos_m"], me["ring_pos_m"], a.circumference, a.length)
            true = " ".join(x for x in FLAGS if f[x]) or "-"
            d_fc = "-" if f["d_fc_m"] is None else f"{f['d_fc_m']:.1f}"
            cells = [str(k), f"{me['lane']}, {me['speed_mps']:.2f}",
                     f"{o['lane']}, {gap:+.1f}, {o['speed_mps']:.2f}", act,
                     f"{f['mode_before']}->{f['mode']}", true, d_fc,
                     f"{f['a_acc_mps2']:+.2f}", f"{f['a_wanted_mps2']:+.2f}",
                     f"{e['commanded_speed_mps']:.2f} -> {e['speed_mps']:.2f}"]
            print("| " + " | ".join(cells) + " |" if a.markdown else "  " + "  ".join(cells))
        print()
    print("## Mechanisms" if a.markdown else "mechanisms:")
    for why, n in counts.most_common():
        print(f"- {n} of {len(collisions)}: {why}")
    if a.check and not check(con, run):
        sys.exit(1)


if __name__ == "__main__":
    main()
