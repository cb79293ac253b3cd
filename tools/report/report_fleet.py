"""The fleet's energy (issue 23, docs/evaluation.md "The fleet's energy"): per cell the MPGe of
the fleet's totals (the ego and every car), of the cars alone and of the ego, with delta-method
95 % intervals (view cell_fleet); a figure of the fleet's MPGe against n_c per ego policy; and,
on the same episodes (common random numbers), what each ego policy costs or saves the cars around
it against a reference ego: the paired difference of the cars' MPGe of totals and of the cars'
energy per episode."""
import math
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from report_figures import LABEL  # noqa: E402

Z = 1.959963984540054
GAMMA = 33.705 * 3.6e6 / 1609.344  # MPGe per (m / J), as mpge() in powertrain/bev_powertrain
REFERENCE = ["av_with_e", "level0"]  # the first present is the paired comparisons' reference


def cells(con, campaign_id):
    """{(policy, env, cars, fleet): row of cell_fleet}; empty for a campaign without fleet rows."""
    have = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'view'")}
    if "cell_fleet" not in have:
        return {}
    con_rows = con.execute(
        "SELECT policy, environment, cars, fleet, episodes, mpge, mpge_half FROM cell_fleet "
        "WHERE campaign_id = ? ORDER BY position, cars", (campaign_id,)).fetchall()
    return {(p, e, c, f): {"episodes": n, "mpge": m, "half": h} for p, e, c, f, n, m, h in con_rows}


def episodes(con, campaign_id, fleet):
    """{(policy, env, cars): {episode: (distance, energy)}} of one group."""
    out = defaultdict(dict)
    for p, e, c, k, d, j in con.execute(
            "SELECT c.policy, c.environment, c.cars, f.episode, f.distance_m, f.energy_j "
            "FROM campaign_cells c JOIN fleet_energy f ON f.run_id = c.run_id "
            "AND f.episode < c.episodes WHERE c.campaign_id = ? AND f.fleet = ?",
            (campaign_id, fleet)):
        out[(p, e, c)][k] = (d, j)
    return out


def ratio_terms(pairs):
    """MPGe of the totals and each episode's delta-method term (d_i - r e_i) / mean(e)."""
    n = len(pairs)
    dist, energy = sum(d for d, _ in pairs), sum(j for _, j in pairs)
    if n == 0 or energy <= 0:
        return math.nan, []
    r = dist / energy
    return GAMMA * r, [GAMMA * (d - r * j) / (energy / n) for d, j in pairs]


def mean_half(xs):
    n = len(xs)
    if n < 2:
        return (xs[0] if xs else math.nan), math.nan
    m = sum(xs) / n
    return m, Z * math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1) / n)


def fmt(m, h, digits=1):
    if m is None or (isinstance(m, float) and math.isnan(m)):
        return "-"
    return f"{m:.{digits}f}" + ("" if h is None or math.isnan(h) else f" +- {h:.{digits}f}")


def figure(table, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    n = 0
    for ax, group, title in [(axes[0], "all", "the fleet (ego and cars)"),
                             (axes[1], "cars", "the cars around the ego")]:
        for (p, e) in sorted({(p, e) for (p, e, _, f) in table if f == group}):
            rows = sorted((c, r) for (q, x, c, f), r in table.items()
                          if q == p and x == e and f == group and r["mpge"] is not None)
            if not rows:
                continue
            xs = [c for c, _ in rows]
            ys = [r["mpge"] for _, r in rows]
            hs = [r["half"] or 0.0 for _, r in rows]
            ax.errorbar(xs, ys, yerr=hs, marker="o", capsize=3,
                        label=f"ego: {LABEL.get(p, p)}" + ("" if e == "mix" else f" vs {e}"))
            n += len(xs)
        ax.set_xlabel("n_c (cars around the ego)")
        ax.set_ylabel("MPGe of the totals")
        ax.set_title(title)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return n


def section(doc, con, campaign_id, path):
    """The report's section; returns the points drawn (0 without fleet rows)."""
    table = cells(con, campaign_id)
    doc.h(2, "The fleet's energy")
    if not table:
        doc.p("No fleet energy in this campaign (episodes stored before results schema 7, or with "
              "`fleet.energy: off`; docs/results-schema.md).")
        return 0
    n = figure(table, path)
    doc.p("Every car runs the BEV powertrain of its level's vehicle on its commanded speed, as the "
          "ego does (`fleet.vehicles`, default the ego's vehicle; the cars start at "
          "`fleet.soc_start_pct`). MPGe here is of the totals: the group's distance over its "
          "battery energy, summed over the cell's episodes (every episode counts, also one whose "
          "ego ends with a net regeneration); 95 % intervals by the delta method over episodes. "
          "A car removed after a collision counts until its removal; an ego collision ends the "
          "episode for everyone.")
    doc.img(path, "the fleet's MPGe against n_c")
    rows = []
    for (p, e, c, f), r in sorted(table.items(), key=lambda kv: (kv[0][1], kv[0][0], kv[0][2])):
        if f != "all":
            continue
        cars = table.get((p, e, c, "cars"), {})
        ego = table.get((p, e, c, "ego"), {})
        rows.append([LABEL.get(p, p), e, c, r["episodes"], fmt(r["mpge"], r["half"]),
                     fmt(cars.get("mpge"), cars.get("half")), fmt(ego.get("mpge"), ego.get("half"))])
    doc.table(["ego", "environment", "n_c", "episodes", "fleet MPGe [95 %]", "cars' MPGe",
               "ego's MPGe"], rows)

    policies = sorted({p for (p, _, _, _) in table})
    ref = next((p for p in REFERENCE if p in policies), None)
    if ref is None or len(policies) < 2:
        return n
    cars = episodes(con, campaign_id, "cars")
    fleet = episodes(con, campaign_id, "all")
    doc.h(3, f"What the ego's policy costs or saves the cars, against {LABEL.get(ref, ref)}")
    doc.p(f"Paired on the same episodes (same n_c, same starts and the traffic's own random "
          f"streams): each policy minus {LABEL.get(ref, ref)} as the ego. The cars' MPGe of the "
          f"totals with the paired delta-method interval, and the cars' and the fleet's energy per "
          f"episode (an episode that an ego collision ends early has less of it).")
    out = []
    for (p, e, c) in sorted(cars, key=lambda k: (k[1], k[2], k[0])):
        if p == ref or (ref, e, c) not in cars:
            continue
        a, b = cars[(ref, e, c)], cars[(p, e, c)]
        common = sorted(set(a) & set(b))
        m_a, t_a = ratio_terms([a[k] for k in common])
        m_b, t_b = ratio_terms([b[k] for k in common])
        dm = (m_b - m_a, mean_half([x - y for x, y in zip(t_b, t_a)])[1]) if t_a and t_b else (math.nan, math.nan)
        de = mean_half([(b[k][1] - a[k][1]) / 1e3 for k in common])
        fa, fb = fleet[(ref, e, c)], fleet[(p, e, c)]
        df = mean_half([(fb[k][1] - fa[k][1]) / 1e3 for k in common if k in fa and k in fb])
        out.append([LABEL.get(p, p), e, c, len(common), fmt(m_a, math.nan), fmt(m_b, math.nan),
                    fmt(*dm), f"{100 * dm[0] / m_a:+.2f} %" if not math.isnan(dm[0]) and m_a else "-",
                    fmt(*de, 0), fmt(*df, 0)])
    doc.table(["ego", "environment", "n_c", "pairs", f"cars' MPGe, {LABEL.get(ref, ref)}",
               "cars' MPGe, this ego", "difference [95 %]", "relative", "cars' energy / episode, "
               "difference, kJ", "fleet's energy / episode, difference, kJ"], out)
    return n
