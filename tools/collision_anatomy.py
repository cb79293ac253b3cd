#!/usr/bin/python3
"""Anatomy of the ego collisions of a run (issue 9): for every episode that ended in an ego
collision, its kind, the observation the fatal action was chosen on (decoded), whether the ego's
policy had a row there ("kept") or fell back to level-0, the probability of the action taken, and
the policy's most probable action at that observation; then the same summed up.

Needs a run recorded with --record all (ego_steps.observation, policy_source, action_probability:
results schema 2) whose ego is a policy file. The policy file is read from the path in the run's
run_files row (role policy:ego) unless --policy names one.

  tools/collision_anatomy.py RESULTS.db [--run N] [--policy FILE] [--list N]
"""
import argparse
import collections
import sqlite3
import struct
import sys

ACTIONS = ["maintain", "accelerate", "decelerate", "hard_accelerate", "hard_decelerate",
           "move_left", "move_right"]
NEIGHBOURS = ["front", "front_left", "front_right", "rear_left", "rear_right"]
RANGE = ["close", "nominal", "far"]
RATE = ["approaching", "stable", "moving_away"]
LANE = ["right", "middle", "left"]
LEVEL3 = ["low", "medium", "high"]


def read_policy(path):
    """observation index -> (visits, pi[7]) of a policy file (docs/policy-file.md)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"ECOSIMPL":
        sys.exit(f"{path}: not an ecosim policy file")
    pos = 8
    version, observations, actions, min_visits = struct.unpack_from("<4I", data, pos)
    pos += 16
    seed, episodes, states = struct.unpack_from("<3Q", data, pos)
    pos += 24
    for _ in range(3):  # name, revision, training configuration
        (n,) = struct.unpack_from("<I", data, pos)
        pos += 4 + n
    rows = {}
    for _ in range(states):
        o, visits = struct.unpack_from("<IQ", data, pos)
        pos += 12
        rows[o] = (visits, struct.unpack_from("<7f", data, pos))
        pos += 28
    return rows, observations


def decode(index, count):
    """The observation's values in words (the base-3 digits of docs/policy-file.md)."""
    v = []
    for _ in range(count):
        v.append(index % 3)
        index //= 3
    words = [f"{NEIGHBOURS[k]} {RANGE[v[2 * k]]}/{RATE[v[2 * k + 1]]}" for k in range(5)]
    words.append(f"lane {LANE[v[10]]}")
    if count == 13:
        words += [f"speed {LEVEL3[v[11]]}", f"SOC {LEVEL3[v[12]]}"]
    return ", ".join(words)


def braking_cannot_avoid(con, run, ep, step, other, circumference=500.0, length=6.0,
                         hard=5.0, floor=17.22):
    """For a rear-end: True if even hard braking from the ego's speed at the step's start (down to
    the speed floor, as the kinematics allow) covers more than the gap plus what the car ahead
    actually drove in that step: no speed command could have avoided it then."""
    rows = {(v, st): (s, sp, lane) for v, st, s, sp, lane in con.execute(
        "SELECT vehicle, step, ring_pos_m, speed_mps, lane FROM vehicle_steps WHERE run_id = ? "
        "AND episode = ? AND step IN (?, ?) AND vehicle IN (0, ?)", (run, ep, step - 1, step, other))}
    try:
        e0, o0, o1 = rows[(0, step - 1)], rows[(other, step - 1)], rows[(other, step)]
    except KeyError:
        return None
    ahead = (o0[0] - e0[0]) % circumference
    if ahead > circumference / 2:  # the other car was behind: not the ego's rear-end
        return None
    gap = ahead - length
    other_travel = (o1[0] - o0[0]) % circumference
    ego_min_travel = (e0[1] + max(e0[1] - hard, floor)) / 2
    return gap + other_travel - ego_min_travel < 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("db")
    ap.add_argument("--run", type=int, help="run id (default: the newest run with ego collisions)")
    ap.add_argument("--policy", help="the ego's policy file (default: the run's policy:ego file)")
    ap.add_argument("--list", type=int, default=20, help="collisions to list one by one (default 20)")
    a = ap.parse_args()
    con = sqlite3.connect(f"file:{a.db}?mode=ro", uri=True)
    cols = {r[1] for r in con.execute("PRAGMA table_info(ego_steps)")}
    if "policy_source" not in cols:
        sys.exit(f"{a.db}: results schema 1 has no per-step observations; rerun with this ecosim")
    run = a.run
    if run is None:
        row = con.execute("SELECT max(run_id) FROM episodes WHERE collision_step IS NOT NULL").fetchone()
        if row[0] is None:
            sys.exit(f"{a.db}: no episode ended in an ego collision")
        run = row[0]
    policy_path = a.policy
    if policy_path is None:
        row = con.execute("SELECT path FROM run_files WHERE run_id = ? AND role = 'policy:ego'",
                          (run,)).fetchone()
        if row is None:
            sys.exit(f"{a.db}: run {run}'s ego is not a policy file; pass --policy")
        policy_path = row[0]
    rows, count = read_policy(policy_path)
    episodes = con.execute("SELECT count(*), sum(collision_step IS NOT NULL), sum(steps_recorded) "
                           "FROM episodes WHERE run_id = ?", (run,)).fetchone()
    hits = con.execute(
        "SELECT e.episode, e.collision_kind, e.collision_step, s.action, s.observation, "
        "s.policy_source, s.action_probability, c.vehicle_b, "
        "(SELECT v.level FROM vehicle_steps v WHERE v.run_id = e.run_id AND v.episode = e.episode "
        " AND v.step = 0 AND v.vehicle = c.vehicle_b) "
        "FROM episodes e JOIN ego_steps s ON s.run_id = e.run_id AND s.episode = e.episode "
        "AND s.step = e.collision_step "
        "LEFT JOIN collisions c ON c.run_id = e.run_id AND c.episode = e.episode "
        "AND c.step = e.collision_step AND c.vehicle_a = 0 "
        "WHERE e.run_id = ? AND e.collision_step IS NOT NULL ORDER BY e.episode", (run,)).fetchall()
    print(f"run {run} of {a.db}: {episodes[1]} of {episodes[0]} episodes ended in an ego collision "
          f"({episodes[2]} recorded with steps); ego policy {policy_path} ({len(rows)} kept states)")
    seen = set()
    summary = collections.Counter()
    probs = collections.defaultdict(list)
    greedy_taken = collections.Counter()
    by_action = collections.Counter()
    unavoidable = collections.Counter()  # rear-ends by action: braking could not have avoided
    print(f"\n{'episode':>7} {'kind':<12} {'step':>4} {'action':<16} {'source':<8} {'p(action)':>9} "
          f"{'most probable there':<20} other car   observation")
    listed = 0
    for ep, kind, step, action, obs, source, prob, other, level in hits:
        if (ep, step) in seen:  # one row per episode (a collision with two cars at once)
            continue
        seen.add((ep, step))
        source = source or "-"
        row = rows.get(obs) if obs is not None else None
        greedy = ACTIONS[max(range(7), key=lambda k: row[1][k])] if row else "level-0 rule"
        summary[(kind, source)] += 1
        by_action[(kind, ACTIONS[action])] += 1
        if kind == "rear_end" and other is not None:
            if braking_cannot_avoid(con, run, ep, step, other):
                unavoidable[ACTIONS[action]] += 1
        if prob is not None:
            probs[source].append(prob)
        if row and ACTIONS[action] == greedy:
            greedy_taken[source] += 1
        if listed < a.list:
            other_txt = f"car {other} (L{level})" if other is not None else "-"
            print(f"{ep:>7} {kind:<12} {step:>4} {ACTIONS[action]:<16} {source:<8} "
                  f"{(prob if prob is not None else float('nan')):>9.3f} {greedy:<20} {other_txt:<11} "
                  f"{decode(obs, count) if obs is not None else '-'}")
            listed += 1
    n = len(seen)
    print(f"\n{n} ego collisions by kind and source of the fatal action:")
    for (kind, source), k in sorted(summary.items(), key=lambda x: -x[1]):
        print(f"  {kind:<12} {source:<8} {k:>5}  ({100 * k / max(1, n):.1f} %)")
    print("\nby kind and fatal action:")
    for (kind, act), k in sorted(by_action.items(), key=lambda x: -x[1]):
        print(f"  {kind:<12} {act:<16} {k:>5}")
    rear = sum(k for (kind, _), k in by_action.items() if kind == "rear_end")
    print(f"\nrear-ends no speed command could have avoided at their step (hard braking to the "
          f"17.22 m/s floor still covers more than the gap plus the car ahead's travel): "
          f"{sum(unavoidable.values())} of {rear}; by the action taken: "
          + ", ".join(f"{a} {k}" for a, k in unavoidable.most_common()))
    for source, ps in sorted(probs.items()):
        ps = sorted(ps)
        print(f"\n{source}: {len(ps)} fatal actions; probability of the action taken: median "
              f"{ps[len(ps) // 2]:.3f}, below 0.5 in {sum(p < 0.5 for p in ps)}; the policy's most "
              f"probable action in {greedy_taken[source]}")


if __name__ == "__main__":
    main()
