"""Why the ego collides (issue 32, docs/results-schema.md "collisions"): every ego collision of the
campaign by its anatomy's class, per policy and environment over the densities, as counts and
shares, a stacked-bar figure of the shares, and a sentence per policy naming its main cause."""
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from report_figures import LABEL  # noqa: E402

# The classes, in the order of the table and the bars, with what each means in a sentence.
CLASSES = [
    ("ego_merged", "the ego changing lane into another car", "its own lane changes"),
    ("cut_in", "another car changing lane into the ego", "cars cutting in on it"),
    ("both_moved", "both changing lane", "lane changes of both"),
    ("struck_ahead", "rear-end: the ego into the car ahead", "running into the car ahead"),
    ("struck_from_behind", "rear-end: a car from behind into the ego",
     "cars running into it from behind"),
    ("other", "neither changing lane, not a rear-end", "other contacts"),
    ("unknown", "no anatomy (stored before results schema 9)", "collisions of unknown anatomy"),
]
COLOURS = ["#d62728", "#ff7f0e", "#9467bd", "#1f77b4", "#17becf", "#7f7f7f", "#cccccc"]

CLASS_SQL = """CASE WHEN k.mover IS NULL THEN 'unknown'
  WHEN k.mover = 'ego' THEN 'ego_merged' WHEN k.mover = 'other' THEN 'cut_in'
  WHEN k.mover = 'both' THEN 'both_moved'
  WHEN k.rear_end = 'struck_ahead' THEN 'struck_ahead'
  WHEN k.rear_end = 'struck_from_behind' THEN 'struck_from_behind' ELSE 'other' END"""


def counts(con, campaign_id):
    """{(policy, environment): {class: ego collision rows}} over the cells' episodes."""
    have = {r[1] for r in con.execute("PRAGMA table_info(collisions)")}
    sql = CLASS_SQL if "mover" in have else "'unknown'"
    out = defaultdict(lambda: defaultdict(int))
    for p, e, cls, n in con.execute(
            f"SELECT c.policy, c.environment, {sql} AS cls, count(*) FROM campaign_cells c "
            "JOIN collisions k ON k.run_id = c.run_id AND k.episode < c.episodes "
            "WHERE c.campaign_id = ? AND k.vehicle_a = 0 GROUP BY c.policy, c.environment, cls",
            (campaign_id,)):
        out[(p, e)][cls] = n
    return out


def figure(table, path):
    keys = sorted(table, key=lambda k: (k[1], k[0]))
    fig, ax = plt.subplots(figsize=(12, 0.45 * len(keys) + 1.6))
    left = [0.0] * len(keys)
    for (cls, label, _), colour in zip(CLASSES, COLOURS):
        shares = [100.0 * table[k].get(cls, 0) / max(1, sum(table[k].values())) for k in keys]
        if not any(shares):
            continue
        ax.barh(range(len(keys)), shares, left=left, color=colour, label=label)
        left = [a + b for a, b in zip(left, shares)]
    ax.set_yticks(range(len(keys)))
    ax.set_yticklabels([f"{LABEL.get(p, p)} vs {e} ({sum(table[(p, e)].values())})"
                        for p, e in keys])
    ax.set_xlabel("share of ego collisions, %")
    ax.set_xlim(0, 100)
    ax.invert_yaxis()
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return len(keys)


def section(doc, con, campaign_id, path):
    """The report's section; returns the bars drawn."""
    doc.h(2, "Why the ego collides")
    table = counts(con, campaign_id)
    if not table:
        doc.p("No ego collision in this campaign.")
        return 0
    n = figure(table, path)
    doc.p("Every ego collision (a row of `collisions` with the ego, over all densities) by who was "
          "changing lane in the fatal step and, when neither was, by which car ran into which. The "
          "anatomy is computed by the episode loop (docs/results-schema.md); collisions stored "
          "before results schema 9 have none.")
    doc.img(path, "ego collisions by their anatomy's class, per policy and environment")
    rows = []
    sentences = []
    for (p, e) in sorted(table, key=lambda k: (k[1], k[0])):
        c = table[(p, e)]
        total = sum(c.values())
        rows.append([LABEL.get(p, p), e, total] +
                    [f"{c.get(cls, 0)} ({100.0 * c.get(cls, 0) / total:.0f} %)"
                     for cls, _, _ in CLASSES])
        main = max(CLASSES, key=lambda k: c.get(k[0], 0))
        sentences.append(f"{LABEL.get(p, p)} vs {e}: mostly {main[2]} "
                         f"({c.get(main[0], 0)} of {total}, "
                         f"{100.0 * c.get(main[0], 0) / total:.0f} %).")
    doc.table(["policy", "traffic", "ego collisions"] + [label for _, label, _ in CLASSES], rows)
    for s in sentences:
        doc.p(s)
    return n
