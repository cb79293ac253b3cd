"""The paper's figures 1.3-1.6 as PNG, every point with its 95 % interval."""
import sqlite3

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABEL = {"av_with_e": "AV w/ e", "av_without_e": "AV w/o e", "fsm": "FSM", "level0": "level-0",
         "level1": "level-1", "level2": "level-2"}
ENV_LABEL = {"mix": "vs Mix", "level0": "vs Level-0", "level1": "vs Level-1"}

# metric key -> (estimate column, interval columns or half width column)
METRICS = {
    "collision": ("collision_rate_pct", ("collision_rate_lo_pct", "collision_rate_hi_pct")),
    "filtered": ("collision_rate_filtered_pct",
                 ("collision_rate_filtered_lo_pct", "collision_rate_filtered_hi_pct")),
    "lane_changes": ("lane_changes", "lane_changes_half"),
    "mpge": ("mpge", "mpge_half"),
    "speed": ("mean_speed_mps", "mean_speed_half"),
}
# estimate column -> label: the metric table's (src/results/cell_metric_table.cpp), which every
# database ecosim writes holds in the view cell_metric_labels.
LABELS = {}


def use_labels(con):
    """Reads the metric labels of the database; one last written before the view (issue 34) has
    none until ecosim writes to it again, and its axes name the columns."""
    try:
        LABELS.update(con.execute("SELECT estimate_column, label FROM cell_metric_labels"))
    except sqlite3.OperationalError:
        pass


def metric_label(metric):
    est = METRICS[metric][0]
    return LABELS.get(est, est)


def label(policy, env=None, filtered=False):
    """"level-1 vs Mix w/ filter"; a series `<policy>+addon` (the safety add-on, issue 20) is
    "<policy> vs <env> w/ add-on"."""
    addon = policy.endswith("+addon")
    base = policy[:-len("+addon")] if addon else policy
    s = LABEL.get(base, base)
    if env is not None:
        s += " " + ENV_LABEL.get(env, "vs " + env)
    return s + (" w/ filter" if filtered else "") + (" w/ add-on" if addon else "")


def series(metrics, policy, env, metric):
    """(xs, ys, lower errors, upper errors) over the densities present, in n_c order."""
    est, iv = METRICS[metric]
    rows = sorted((m for (p, e, _), m in metrics.items() if p == policy and e == env),
                  key=lambda m: m["cars"])
    xs, ys, lo, hi = [], [], [], []
    for m in rows:
        y = m[est]
        if y is None:
            continue
        if isinstance(iv, tuple):
            a, b = m[iv[0]], m[iv[1]]
        else:
            h = m[iv] or 0.0
            a, b = y - h, y + h
        xs.append(m["cars"])
        ys.append(y)
        lo.append(max(y - a, 0.0))
        hi.append(max(b - y, 0.0))
    return xs, ys, lo, hi


def draw(ax, metrics, lines, metric, title):
    """`lines`: [(policy, env, metric override or None, style)]. Returns the points drawn."""
    n = 0
    for policy, env, m, style in lines:
        key = m or metric
        xs, ys, lo, hi = series(metrics, policy, env, key)
        if not xs:
            continue
        ax.errorbar(xs, ys, yerr=[lo, hi], fmt=style, capsize=2, markersize=3, linewidth=1,
                    label=label(policy, env, key == "filtered"))
        n += len(xs)
    ax.set_xlabel("surrounding cars $n_c$")
    ax.set_ylabel(metric_label(metric))
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    if n:
        ax.legend(fontsize=7)
    return n


def figure_1_3(curves, path):
    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    n = 0
    for name in ["level1", "level2", "av_with_e", "av_without_e"]:
        rows = curves.get(name)
        if rows:
            ax.plot([r[0] for r in rows], [r[1] for r in rows], label=LABEL.get(name, name))
            n += len(rows)
    ax.set_xlabel("training episodes")
    ax.set_ylabel("average reward $\\bar R$")
    ax.set_title("Fig. 1.3 average reward during training", fontsize=10)
    ax.grid(alpha=0.3)
    if n:
        ax.legend(fontsize=8)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return n


def figure_1_4(metrics, path):
    av = [(p, "mix", None, s) for p, s in
          [("av_with_e", "o-"), ("av_without_e", "s--"), ("fsm", "^:"),
           ("av_with_e+addon", "D-.")]]
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), constrained_layout=True)
    n = 0
    for ax, (metric, title) in zip(axes.flat, [
            ("collision", "(a) collision rate"), ("lane_changes", "(b) lane changes per episode"),
            ("mpge", "(c) MPGe"), ("speed", "(d) mean speed")]):
        n += draw(ax, metrics, av, metric, "Fig. 1.4 " + title + ", vs Mix")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return n


LEVEL_K = ["level0", "level1", "level2", "av_with_e"]
STYLE = {"level0": "o", "level1": "s", "level2": "^", "av_with_e": "D"}


def figure_1_5(metrics, path):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True)
    n = draw(axes[0], metrics, [(p, "level0", None, STYLE[p] + "-") for p in LEVEL_K],
             "collision", "Fig. 1.5 collision rate vs Level-0")
    lines = [(p, "mix", None, STYLE[p] + "--") for p in LEVEL_K]
    lines.append(("level1", "mix", "filtered", "x:"))
    lines.append(("level1+addon", "mix", None, "P-."))
    n += draw(axes[1], metrics, lines, "collision",
              "Fig. 1.5 collision rate vs Mix (and w/ filter, w/ add-on)")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return n


def figure_1_6(metrics, path):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True)
    n = 0
    for ax, metric, title in [(axes[0], "lane_changes", "(a) lane changes per episode"),
                              (axes[1], "speed", "(b) mean speed")]:
        lines = [(p, "level0", None, STYLE[p] + "-") for p in LEVEL_K]
        lines += [(p, "mix", None, STYLE[p] + "--") for p in LEVEL_K]
        n += draw(ax, metrics, lines, metric, "Fig. 1.6 " + title)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return n
