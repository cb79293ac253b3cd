"""The safety add-on beside the filter (issue 20, docs/evaluation.md): per cell, the aborts, the
collision rate plain, w/ filter and w/ add-on, the problem-scenario collisions the add-on avoided,
and what it cost in speed and MPGe. A series `<policy>+addon` is the policy with the add-on; both
series of a pair met the same episodes (common random numbers)."""
from report_findings import fmt

ADDON = "+addon"


def pairs(metrics):
    """[(base policy, environment)] for which the campaign has both series."""
    have = {(p, e) for (p, e, _) in metrics}
    return sorted({(p[:-len(ADDON)], e) for (p, e) in have
                   if p.endswith(ADDON) and (p[:-len(ADDON)], e) in have})


def scenario_collisions(m):
    """Ego collisions in one of the two problem scenarios: those the filter leaves out."""
    return m["ego_collisions"] - m["ego_collisions_filtered"]


def difference(a, b, col, digits):
    return "-" if a[col] is None or b[col] is None else f"{b[col] - a[col]:+.{digits}f}"


def table(doc, metrics, base, env, label):
    rows = []
    tot = {"n_a": 0, "n_b": 0, "k": 0, "kf": 0, "kb": 0, "sa": 0, "sb": 0, "aborts": 0}
    cars = sorted({c for (p, e, c) in metrics if p == base and e == env} &
                  {c for (p, e, c) in metrics if p == base + ADDON and e == env})
    for c in cars:
        a, b = metrics[(base, env, c)], metrics[(base + ADDON, env, c)]
        sa, sb = scenario_collisions(a), scenario_collisions(b)
        rows.append([c, b["episodes"], "-" if b["addon_aborts"] is None else b["addon_aborts"],
                     f"{fmt(a['collision_rate_pct'], 1)}",
                     f"{fmt(a['collision_rate_filtered_pct'], 1)}",
                     f"{fmt(b['collision_rate_pct'], 1)} [{fmt(b['collision_rate_lo_pct'], 1)}, "
                     f"{fmt(b['collision_rate_hi_pct'], 1)}]",
                     sa, sb, sa - sb,
                     f"{b['collision_rate_pct'] - a['collision_rate_filtered_pct']:+.1f}",
                     difference(a, b, "mean_speed_mps", 2), difference(a, b, "mpge", 1)])
        tot["n_a"] += a["episodes"]
        tot["n_b"] += b["episodes"]
        tot["k"] += a["ego_collisions"]
        tot["kf"] += a["ego_collisions_filtered"]
        tot["kb"] += b["ego_collisions"]
        tot["sa"] += sa
        tot["sb"] += sb
        tot["aborts"] += b["addon_aborts"] or 0
    if not rows:
        return None
    plain = 100.0 * tot["k"] / tot["n_a"]
    filtered = 100.0 * tot["kf"] / tot["n_a"]
    added = 100.0 * tot["kb"] / tot["n_b"]
    rows.append(["all", tot["n_b"], tot["aborts"], fmt(plain, 2), fmt(filtered, 2), fmt(added, 2),
                 tot["sa"], tot["sb"], tot["sa"] - tot["sb"], f"{added - filtered:+.2f}", "", ""])
    doc.h(3, f"{label} vs {env}")
    doc.table(["n_c", "episodes", "aborts", "collision rate, plain %", "w/ filter %",
               "w/ add-on % [95 %]", "scenario collisions, plain", "w/ add-on",
               "avoided", "w/ add-on - w/ filter, points", "speed, add-on - plain, m/s",
               "MPGe, add-on - plain"], rows)
    doc.p(f"Over all densities: {fmt(plain, 2)} % plain, {fmt(filtered, 2)} % w/ filter, "
          f"{fmt(added, 2)} % w/ add-on; the add-on is {abs(added - filtered):.2f} points "
          f"{'above' if added >= filtered else 'below'} the filter, and it avoided "
          f"{tot['sa'] - tot['sb']} of the {tot['sa']} problem-scenario collisions "
          f"({tot['aborts']} aborts).")
    return added - filtered


def section(doc, metrics, label_of):
    doc.h(2, "The safety add-on beside the filter")
    found = pairs(metrics)
    if not found:
        doc.p("No series with the add-on in this campaign (a policy entry "
              "`{policy: ..., addon: return_to_lane}`, docs/evaluation.md).")
        return
    doc.p("\"w/ filter\" is what would be saved if the two problem scenarios never happened; the "
          "add-on (`ego.addon: return_to_lane`) is what an ego that gives up its lane change when "
          "one starts saves, in episodes drawn alike (common random numbers). Aborts: lane changes "
          "given up (not started, or taken back mid-way). Scenario collisions: ego collisions "
          "classed as one of the two scenarios; avoided: plain minus w/ add-on (the add-on changes "
          "what follows, so an episode can also collide otherwise).")
    for base, env in found:
        table(doc, metrics, base, env, label_of(base))
