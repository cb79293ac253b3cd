"""The paper's five findings (spec section 7), each decided from the data by a rule that is stated
before the numbers. The rules were written from the paper's wording, before this campaign's
results were looked at, and are not tuned to them; their thresholds are in RULES."""
import math

Z = 1.959963984540054

# Each finding: its claim (spec section 7) and the rule that decides it, as printed in the report.
RULES = {
    1: ("Level-0 is the most conservative (no lane changes, lowest speed, lowest collision rate); "
        "level-1 the most aggressive (most lane changes, highest speed); level-2 in between.",
        "In each of the environments vs Level-0 and vs Mix, with every metric averaged over the "
        "campaign's densities (mean of the cell estimates): (a) level-0 makes 0 lane changes; "
        "(b) level-0 has the lowest mean speed and (c) the lowest collision rate of level-0/1/2; "
        "(d) level-1 has the most lane changes and (e) the highest mean speed; (f) level-2 lies "
        "between level-0 and level-1 in lane changes and in speed. Holds if every part holds in "
        "both environments."),
    2: ("Level-1 has a very low collision rate against level-0 traffic but the highest against the "
        "mix; filtering the two problem scenarios reduces it markedly.",
        "Collision rates averaged over the campaign's densities: (a) level-1 vs Level-0 is at most "
        "one third of level-1 vs Mix; (b) vs Mix, level-1's is the highest of level-0, level-1, "
        "level-2 and AV w/ e; (c) the w/ filter rate of level-1 vs Mix is at least 25 % (relative) "
        "below its unfiltered rate. Holds if all three hold."),
    3: ("In the mix, AV w/ e has the lowest collision rate of all policies that change lanes and "
        "the highest MPGe of the three AV policies (AV w/ e, AV w/o e, FSM).",
        "Vs Mix, pooled over the campaign's densities and paired by episode (common random "
        "numbers: episode k at n_c draws the same start for every policy): (a) for each of "
        "level-1, level-2, AV w/o e and FSM, the 95 % interval of the paired difference in "
        "collision (AV w/ e minus the other, per episode 0/1) lies below 0; (b) for AV w/o e and "
        "FSM, the 95 % interval of the paired MPGe difference (AV w/ e minus the other, episodes "
        "where both have an MPGe) lies above 0. Holds if all hold."),
    4: ("MPGe of the RL policies rises as traffic gets denser and speed falls; at 30 cars AV w/ e "
        "drives about 20.5 m/s against about 24.5 m/s for the FSM, and MPGe differs by tens of "
        "percent.",
        "Vs Mix, over the densities n_c >= 1 of the campaign: (a) for AV w/ e and for AV w/o e, "
        "the Pearson correlation of n_c with MPGe is above +0.5 and (b) with mean speed below "
        "-0.5; at the largest density (30 in the paper's design): (c) AV w/ e's mean speed is at "
        "least 2 m/s below the FSM's (the paper: 4) and (d) its MPGe at least 10 % above the "
        "FSM's. The absolute speeds are shown against the paper's 20.5 and 24.5 m/s but do not "
        "decide (the chapter asks for trends). The FSM's speed at n_c = 30 was a calibration "
        "target of the world (the ring's circumference, docs/world.md), so (c), which rests on "
        "it, is shown but is no evidence and does not decide. Holds if (a), (b) and (d) hold."),
    5: ("AV w/ e makes nearly the same number of lane changes at every density; in empty traffic "
        "it makes close to one lane change, moving to the right-most lane.",
        "Vs Mix: (a) the range (largest minus smallest) of AV w/ e's mean lane changes per episode "
        "over the densities n_c >= 1 is at most 1.0; (b) at n_c = 0 its mean is within [0.5, 1.5]; "
        "(c) at n_c = 0 at least half of its episodes end in the right-most lane (lane 0), "
        "measured only when the campaign stored per-step rows (`--record all`), else not "
        "evaluated. Holds if (a) and (b) hold and (c) holds or is not evaluated (said so)."),
}


def fmt(x, d=2):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{d}f}"


def mean_over(metrics, policy, env, col, min_cars=0):
    v = [m[col] for (p, e, c), m in metrics.items()
         if p == policy and e == env and c >= min_cars and m[col] is not None]
    return sum(v) / len(v) if v else None


def pearson(xs, ys):
    n = len(xs)
    if n < 3:
        return None
    mx, my = sum(xs) / n, sum(ys) / n
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    sxx = sum((x - mx) ** 2 for x in xs)
    syy = sum((y - my) ** 2 for y in ys)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else None


def paired(diffs):
    """Mean and 95 % interval of paired differences."""
    n = len(diffs)
    if n < 2:
        return None
    m = sum(diffs) / n
    var = sum((d - m) ** 2 for d in diffs) / (n - 1)
    h = Z * math.sqrt(var / n)
    return m, m - h, m + h, n


def unpaired_half(a, b):
    """Half width of the 95 % interval of mean(a) - mean(b) as if a and b were independent."""
    def var(v):
        m = sum(v) / len(v)
        return sum((x - m) ** 2 for x in v) / (len(v) - 1)
    return Z * math.sqrt(var(a) / len(a) + var(b) / len(b))


class Part:
    """One part of a finding's rule. `decides`: False for a part that is shown but is no
    evidence (a calibration target of the world)."""
    def __init__(self, name, holds, numbers, decides=True):
        self.name, self.holds, self.numbers, self.decides = name, holds, numbers, decides


def verdict(parts):
    parts = [p for p in parts if p.decides]
    if any(p.holds is None and not p.name.startswith("(c) lane at") for p in parts):
        return "not evaluated (cells missing)"
    return "holds" if all(p.holds in (True, None) for p in parts) else "does not hold"


def finding_1(metrics, _ctx):
    parts = []
    for env in ["level0", "mix"]:
        lc = {k: mean_over(metrics, k, env, "lane_changes") for k in ["level0", "level1", "level2"]}
        v = {k: mean_over(metrics, k, env, "mean_speed_mps") for k in lc}
        c = {k: mean_over(metrics, k, env, "collision_rate_pct") for k in lc}
        if None in lc.values() or None in v.values() or None in c.values():
            parts.append(Part(f"vs {env}", None, "cells missing"))
            continue
        nums = lambda d, u="": ", ".join(f"{k} {fmt(x)}{u}" for k, x in d.items())  # noqa: E731
        parts += [
            Part(f"(a) vs {env}: level-0 makes 0 lane changes", lc["level0"] == 0,
                 nums(lc)),
            Part(f"(b) vs {env}: level-0 slowest", v["level0"] < min(v["level1"], v["level2"]),
                 nums(v, " m/s")),
            Part(f"(c) vs {env}: level-0 lowest collision rate",
                 c["level0"] < min(c["level1"], c["level2"]), nums(c, " %")),
            Part(f"(d) vs {env}: level-1 most lane changes", lc["level1"] > lc["level2"] and
                 lc["level1"] > lc["level0"], nums(lc)),
            Part(f"(e) vs {env}: level-1 fastest", v["level1"] > max(v["level0"], v["level2"]),
                 nums(v, " m/s")),
            Part(f"(f) vs {env}: level-2 between", lc["level0"] <= lc["level2"] <= lc["level1"] and
                 v["level0"] <= v["level2"] <= v["level1"], "lane changes and speed as above"),
        ]
    return parts


def finding_2(metrics, _ctx):
    r0 = mean_over(metrics, "level1", "level0", "collision_rate_pct")
    rm = mean_over(metrics, "level1", "mix", "collision_rate_pct")
    rf = mean_over(metrics, "level1", "mix", "collision_rate_filtered_pct")
    others = {p: mean_over(metrics, p, "mix", "collision_rate_pct")
              for p in ["level0", "level2", "av_with_e"]}
    if None in (r0, rm, rf) or None in others.values():
        return [Part("level-1 cells", None, "cells missing")]
    return [
        Part("(a) level-1 vs Level-0 <= 1/3 of vs Mix", r0 <= rm / 3,
             f"{fmt(r0)} % vs {fmt(rm)} % (ratio {fmt(r0 / rm if rm else float('nan'))})"),
        Part("(b) level-1 highest vs Mix", rm > max(others.values()),
             f"level-1 {fmt(rm)} %; " + ", ".join(f"{p} {fmt(x)} %" for p, x in others.items())),
        Part("(c) filter reduces level-1 vs Mix by >= 25 %", rf <= 0.75 * rm,
             f"{fmt(rm)} % -> {fmt(rf)} % w/ filter ({fmt(100 * (1 - rf / rm) if rm else 0, 1)} "
             "% lower)"),
    ]


def finding_3(metrics, ctx):
    parts = []
    others = ["level1", "level2", "av_without_e", "fsm"]
    pairs = ctx["paired"]("mix", ["av_with_e"] + others)
    for o in others:
        d = [v["av_with_e"][0] - v[o][0] for v in pairs.values() if "av_with_e" in v and o in v]
        p = paired(d)
        if p is None:
            parts.append(Part(f"(a) collision AV w/ e - {o}", None, "cells missing"))
            continue
        a = [v["av_with_e"][0] for v in pairs.values() if "av_with_e" in v and o in v]
        b = [v[o][0] for v in pairs.values() if "av_with_e" in v and o in v]
        uh = unpaired_half(a, b)
        parts.append(Part(
            f"(a) collision AV w/ e - {o} < 0", p[2] < 0,
            f"{fmt(100 * p[0])} points [{fmt(100 * p[1])}, {fmt(100 * p[2])}] over {p[3]} paired "
            f"episodes (unpaired interval would be +-{fmt(100 * uh)}, paired +-"
            f"{fmt(100 * (p[2] - p[0]))})"))
    for o in ["av_without_e", "fsm"]:
        sel = [v for v in pairs.values() if "av_with_e" in v and o in v and
               v["av_with_e"][1] is not None and v[o][1] is not None]
        p = paired([v["av_with_e"][1] - v[o][1] for v in sel])
        if p is None:
            parts.append(Part(f"(b) MPGe AV w/ e - {o}", None, "cells missing"))
            continue
        uh = unpaired_half([v["av_with_e"][1] for v in sel], [v[o][1] for v in sel])
        parts.append(Part(f"(b) MPGe AV w/ e - {o} > 0", p[1] > 0,
                          f"{fmt(p[0], 1)} MPGe [{fmt(p[1], 1)}, {fmt(p[2], 1)}] over {p[3]} "
                          f"paired episodes (unpaired interval would be +-{fmt(uh, 1)}, paired "
                          f"+-{fmt(p[2] - p[0], 1)})"))
    return parts


def finding_4(metrics, _ctx):
    parts = []
    for pol in ["av_with_e", "av_without_e"]:
        rows = sorted((c, m) for (p, e, c), m in metrics.items()
                      if p == pol and e == "mix" and c >= 1 and m["mpge"] is not None)
        xs = [c for c, _ in rows]
        rm = pearson(xs, [m["mpge"] for _, m in rows])
        rv = pearson(xs, [m["mean_speed_mps"] for _, m in rows])
        parts.append(Part(f"(a) {pol}: corr(n_c, MPGe) > 0.5", None if rm is None else rm > 0.5,
                          f"r = {fmt(rm)} over {len(xs)} densities"))
        parts.append(Part(f"(b) {pol}: corr(n_c, speed) < -0.5", None if rv is None else rv < -0.5,
                          f"r = {fmt(rv)} over {len(xs)} densities"))
    top = max((c for (p, e, c) in metrics if e == "mix" and p in ("av_with_e", "fsm")),
              default=None)
    a = metrics.get(("av_with_e", "mix", top))
    f = metrics.get(("fsm", "mix", top))
    if a is None or f is None:
        parts.append(Part("(c, d) at the largest density", None, "cells missing"))
        return parts
    dv = f["mean_speed_mps"] - a["mean_speed_mps"]
    parts.append(Part(f"(c) n_c = {top}: AV w/ e at least 2 m/s slower than FSM (does not decide: "
                      "the FSM's speed is a calibration target)", dv >= 2,
                      f"AV w/ e {fmt(a['mean_speed_mps'])} m/s (paper about 20.5), FSM "
                      f"{fmt(f['mean_speed_mps'])} m/s (paper about 24.5, the calibration "
                      f"target): {fmt(dv)} m/s", decides=False))
    rel = 100 * (a["mpge"] / f["mpge"] - 1) if f["mpge"] else None
    parts.append(Part(f"(d) n_c = {top}: AV w/ e MPGe at least 10 % above FSM",
                      None if rel is None else rel >= 10,
                      f"AV w/ e {fmt(a['mpge'], 1)}, FSM {fmt(f['mpge'], 1)}: {fmt(rel, 1)} %"))
    return parts


def finding_5(metrics, ctx):
    lcs = {c: m["lane_changes"] for (p, e, c), m in metrics.items()
           if p == "av_with_e" and e == "mix" and c >= 1}
    parts = []
    if lcs:
        lo, hi = min(lcs.values()), max(lcs.values())
        parts.append(Part("(a) range of lane changes over n_c >= 1 <= 1.0", hi - lo <= 1.0,
                          f"{fmt(lo)} (n_c = {min(lcs, key=lcs.get)}) to {fmt(hi)} "
                          f"(n_c = {max(lcs, key=lcs.get)}): range {fmt(hi - lo)}"))
    else:
        parts.append(Part("(a) lane changes over n_c >= 1", None, "cells missing"))
    z = metrics.get(("av_with_e", "mix", 0))
    if z is None:
        parts.append(Part("(b) lane changes at n_c = 0", None, "cell missing"))
    else:
        parts.append(Part("(b) n_c = 0: lane changes within [0.5, 1.5]",
                          0.5 <= z["lane_changes"] <= 1.5,
                          f"{fmt(z['lane_changes'])} +- {fmt(z['lane_changes_half'])}"))
    lanes = ctx["final_lanes"]("av_with_e", "mix", 0)
    if lanes is None:
        parts.append(Part("(c) lane at the end, n_c = 0", None,
                          "not evaluated: the campaign stored no per-step rows"))
    else:
        share = sum(1 for x in lanes if x == 0) / len(lanes)
        parts.append(Part("(c) lane at the end, n_c = 0: >= 50 % right-most", share >= 0.5,
                          f"{fmt(100 * share, 1)} % of {len(lanes)} episodes"))
    return parts


FINDINGS = [finding_1, finding_2, finding_3, finding_4, finding_5]


def evaluate(metrics, ctx):
    """[(number, claim, rule, parts, verdict)]"""
    out = []
    for i, f in enumerate(FINDINGS, start=1):
        parts = f(metrics, ctx)
        out.append((i, RULES[i][0], RULES[i][1], parts, verdict(parts)))
    return out
