#!/usr/bin/python3
"""`ecosim report RESULTS.db --out DIR`: the paper's figures 1.3-1.6 (PNG), a report in Markdown
and HTML with the tables behind every figure, the provenance of every input, and the paper's five
findings decided by rules stated before the numbers (docs/evaluation.md).

    ecosim_report.py RESULTS.db --out DIR [--campaign NAME] [--training CURVES.db]

Exit codes: 0 written, 2 bad input.
"""
import argparse
import os
import sys
import zlib

try:  # the report's modules are beside this script, on the path as its folder
    import report_figures as figs  # (matplotlib)
except ImportError as e:
    print(f"ecosim report: error: {e}; the report needs Python 3 with matplotlib "
          "(Debian: apt install python3-matplotlib; tools/setup.sh installs it)", file=sys.stderr)
    sys.exit(1)
import report_addon as addon  # noqa: E402
import report_anatomy as anatomy  # noqa: E402
import report_balance as balance  # noqa: E402
import report_data as data  # noqa: E402
import report_findings as findings  # noqa: E402
import report_fleet as fleet  # noqa: E402
from report_document import Document  # noqa: E402


def cell_text(m, metric):
    est, iv = figs.METRICS[metric]
    if m is None or m[est] is None:
        return "-"
    if isinstance(iv, tuple):
        return f"{m[est]:.1f} [{m[iv[0]]:.1f}, {m[iv[1]]:.1f}]"
    h = m[iv]
    return f"{m[est]:.2f} ± {h:.2f}" if h is not None else f"{m[est]:.2f}"


def figure_table(doc, metrics, lines, metric):
    """Rows n_c, one column per series: the numbers behind a figure panel."""
    cars = sorted({c for (p, e, c) in metrics})
    header = ["n_c"] + [figs.label(p, e, (m or metric) == "filtered") for p, e, m, _ in lines]
    rows = []
    for c in cars:
        row = [c] + [cell_text(metrics.get((p, e, c)), m or metric) for p, e, m, _ in lines]
        if any(x != "-" for x in row[1:]):
            rows.append(row)
    doc.table(header, rows)


def file_checksum(path):
    """CRC-32 of a policy file's contents without its 4-byte CRC trailer (the file's own check
    value), as on disk now."""
    try:
        with open(path, "rb") as f:
            b = f.read()
    except OSError:
        return "file not found now"
    return "crc32 %08x of %d bytes (without its trailer), on disk now" % (
        zlib.crc32(b[:-4]) & 0xFFFFFFFF, len(b))


def provenance(doc, con, camp, db):
    versions, files = data.provenance(con, camp["id"])
    doc.h(2, "Provenance")
    doc.p(f"Results database: `{db}`; campaign `{camp['name']}` (id {camp['id']}) from `{camp['file']}`,"
          f" {camp['episodes_per_cell']} episodes per cell, started {camp['started_at']}, "
          f"finished {camp['finished_at'] or 'not yet (partial campaign)'}.")
    doc.p("Last command: `" + camp["command_line"] + "`")
    doc.table(["ecosim version", "git revision", "SUMO version", "cells"],
              [[ev, git, sumo, n] for (ev, git, sumo), n in sorted(versions.items())])
    rows = []
    for (role, path), content in sorted(files.items()):
        extra = file_checksum(path) if role == "policy" else ""
        rows.append([role, f"`{path}`", content.strip(), extra])
    doc.table(["input", "path", "as recorded with the runs", "checksum of the file now"], rows)
    if any("crc32 2144df1c" in content for content in files.values()):
        doc.p("Policy files: these runs were made by an ecosim before the fix of the policy "
              "fingerprint (commit 1595bee), whose crc32 field is the CRC over the whole "
              "file including the file's own CRC trailer: the same constant (2144df1c) for every "
              "intact file. The recorded size and header still tell the files apart, and the "
              "right-hand column gives each file's own check value as found on disk when the "
              "report was made.")
    doc.p("The campaign file as run:")
    doc.pre(camp["file_text"])


def energy_table(doc, metrics, policies):
    """The paper's mean of per-episode MPGe beside the cell's energy as a whole (issue 18):
    docs/evaluation.md defines the columns."""
    rows = []
    for pol in policies:
        for (p, e, c), m in sorted(metrics.items(), key=lambda kv: (kv[0][0], kv[0][2])):
            if p != pol or e != "mix":
                continue
            rows.append([figs.LABEL.get(p, p), c, findings.fmt(m["mpge"], 1),
                         "-" if m["mpge_undefined_episodes"] is None
                         else f"{m['mpge_undefined_episodes']} of {m['episodes']}",
                         findings.fmt(m["mpge_total"], 1), findings.fmt(m["mpge_ke_corrected"], 1)])
    doc.h(3, "Fig. 1.4 (c) beside the cell's energy as a whole")
    if not rows:
        doc.p("No AV cells vs Mix.")
        return
    doc.p("The paper's MPGe is the mean over episodes of each episode's MPGe, undefined (left out) "
          "where the episode's battery energy is not positive (net regeneration: an episode that "
          "starts fast and slows down can end with a charged battery). Beside it, the cell's total "
          "distance over its total battery energy, and the same with each episode's energy "
          "corrected for the change of the ego's kinetic energy between its start and its end, "
          "E_batt - (KE_end - KE_start) (docs/evaluation.md). The findings' rules use the "
          "paper's column. '-': not in this database (results schema before 5).")
    doc.table(["policy", "n_c", "mean MPGe (paper)", "episodes with MPGe undefined",
               "total distance / total energy", "same, kinetic energy corrected"], rows)


def main(argv):
    ap = argparse.ArgumentParser(prog="ecosim report", description=__doc__.split("\n\n")[0])
    ap.add_argument("db")
    ap.add_argument("--out", required=True)
    ap.add_argument("--campaign")
    ap.add_argument("--training", action="append",
                    help="training-curves database for Fig. 1.3, once per training or one for all "
                    "(default: NAME.train.db beside each of the campaign's policy files "
                    "NAME.policy, and training-curves.db beside its AV w/ e policy)")
    a = ap.parse_args(argv)
    try:
        con = data.connect(a.db)
        camp = data.campaign(con, a.db, a.campaign)
        figs.use_labels(con)
    except data.ReportError as e:
        print(f"ecosim report: error: {e}", file=sys.stderr)
        return 2
    try:
        os.makedirs(a.out, exist_ok=True)
        probe = os.path.join(a.out, ".write-test")
        open(probe, "w").close()
        os.remove(probe)
    except OSError as e:
        print(f"ecosim report: error: {a.out}: cannot write the report ({e.strerror})",
              file=sys.stderr)
        return 2
    metrics = data.cell_metrics(con, camp["id"])
    cells = data.cells(con, camp["id"])
    training = a.training
    if training is None:
        training = []
        for role, path in data.provenance(con, camp["id"])[1]:
            if role != "policy":
                continue
            candidates = [os.path.splitext(path)[0] + ".train.db"]
            if "av_with_e" in path:  # the layout before issue 18: one database for all four
                candidates.append(os.path.join(os.path.dirname(path), "training-curves.db"))
            training += [c for c in candidates if os.path.exists(c) and c not in training]
    try:
        curves = data.training_curves(training, required=a.training is not None)
    except data.ReportError as e:
        print(f"ecosim report: error: {e}", file=sys.stderr)
        return 2

    doc = Document()
    title = f"ecosim evaluation report: campaign {camp['name']}"
    doc.h(1, title)
    missing = [c for c in cells if c["stored"] < c["planned"]]
    if missing:
        doc.p(f"**Partial campaign**: {len(missing)} of {len(cells)} cells have fewer episodes "
              "than planned (the list is at the end); every number below is from the episodes "
              "stored.")
    else:
        doc.p(f"Complete campaign: all {len(cells)} cells have their {camp['episodes_per_cell']} "
              "episodes.")
    doc.p("Intervals are 95 %: Wilson score intervals for collision rates, mean ± 1.96 standard "
          "errors for lane changes, MPGe and speed. \"w/ filter\" leaves out the ego collisions of "
          "the paper's two problem scenarios (docs/results-schema.md states the thresholds).")

    outputs = {}
    fig = {}
    fig["1.3"] = os.path.join(a.out, "fig-1.3-training-reward.png")
    outputs["1.3"] = figs.figure_1_3(curves, fig["1.3"])
    fig["1.4"] = os.path.join(a.out, "fig-1.4-av-policies-vs-mix.png")
    outputs["1.4"] = figs.figure_1_4(metrics, fig["1.4"])
    fig["1.5"] = os.path.join(a.out, "fig-1.5-collision-rates.png")
    outputs["1.5"] = figs.figure_1_5(metrics, fig["1.5"])
    fig["1.6"] = os.path.join(a.out, "fig-1.6-lane-changes-and-speed.png")
    outputs["1.6"] = figs.figure_1_6(metrics, fig["1.6"])

    # Findings first: their rules, then the numbers.
    ctx = {"paired": lambda env, pols: data.paired_episodes(con, camp["id"], env, pols),
           "final_lanes": lambda p, e, c: data.final_lanes(con, camp["id"], p, e, c)}
    results = findings.evaluate(metrics, ctx)
    doc.h(2, "The paper's five findings")
    doc.p("Each rule below was fixed before the campaign's numbers were read (tools/report/"
          "report_findings.py, docs/evaluation.md); the policies are the shipped ones, not tuned "
          "to the rules.")
    doc.table(["finding", "verdict"], [[i, v] for i, _, _, _, v in results])
    for i, claim, rule, parts, v in results:
        doc.h(3, f"Finding {i}: {v}")
        doc.p("**Claim** (spec section 7): " + claim)
        doc.p("**Rule**: " + rule)
        doc.table(["part", "holds", "numbers"],
                  [[p.name, {True: "yes", False: "no", None: "not evaluated"}[p.holds], p.numbers]
                   for p in parts])

    doc.h(2, "Fig. 1.3: average reward during training")
    doc.img(fig["1.3"], "Fig. 1.3")
    if curves:
        doc.p("From " + ", ".join(f"`{t}`" for t in training) +
              " (the training runs of the campaign's policies).")
        doc.table(["policy", "blocks", "episodes", "final Rbar"],
                  [[figs.LABEL.get(n, n), len(r), r[-1][0], f"{r[-1][1]:.2f}"]
                   for n, r in sorted(curves.items())])
    else:
        doc.p("No training curves found (looked for NAME.train.db beside each policy file "
              "NAME.policy"
              + (": " + ", ".join(f"`{t}`" for t in training) if training else "") +
              "); pass --training FILE.")

    # The add-on's series (issue 20) only where the campaign has them.
    present = {p for (p, _, _) in metrics}
    av = [(p, "mix", None, "") for p in ["av_with_e", "av_without_e", "fsm"]]
    if "av_with_e+addon" in present:
        av.append(("av_with_e+addon", "mix", None, ""))
    level1_mix = [("level1", "mix", "filtered", "")]
    if "level1+addon" in present:
        level1_mix.append(("level1+addon", "mix", None, ""))
    lk0 = [(p, "level0", None, "") for p in figs.LEVEL_K]
    lkm = [(p, "mix", None, "") for p in figs.LEVEL_K]
    doc.h(2, "Fig. 1.4: the AV policies vs Mix")
    doc.img(fig["1.4"], "Fig. 1.4")
    for metric, name in [("collision", "(a) collision rate, %"),
                         ("lane_changes", "(b) lane changes per episode"),
                         ("mpge", "(c) MPGe"), ("speed", "(d) mean speed, m/s")]:
        doc.h(3, "Fig. 1.4 " + name)
        figure_table(doc, metrics, av, metric)
    energy_table(doc, metrics, ["av_with_e", "av_without_e", "fsm"])
    balance.section(doc, metrics, lambda p: figs.LABEL.get(p, p))
    doc.h(2, "Fig. 1.5: collision rates of level-k and AV w/ e")
    doc.img(fig["1.5"], "Fig. 1.5")
    doc.h(3, "Fig. 1.5 vs Level-0, %")
    figure_table(doc, metrics, lk0, "collision")
    doc.h(3, "Fig. 1.5 vs Mix, level-1 vs Mix w/ filter and w/ add-on, %")
    figure_table(doc, metrics, lkm + level1_mix, "collision")
    addon.section(doc, metrics, lambda p: figs.LABEL.get(p, p))
    doc.h(2, "Fig. 1.6: lane changes and speed of level-k and AV w/ e")
    doc.img(fig["1.6"], "Fig. 1.6")
    for metric, name in [("lane_changes", "(a) lane changes per episode"),
                         ("speed", "(b) mean speed, m/s")]:
        doc.h(3, f"Fig. 1.6 {name}, vs Level-0")
        figure_table(doc, metrics, lk0, metric)
        doc.h(3, f"Fig. 1.6 {name}, vs Mix")
        figure_table(doc, metrics, lkm, metric)

    fig["fleet"] = os.path.join(a.out, "fig-fleet-mpge.png")
    outputs["fleet"] = fleet.section(doc, con, camp["id"], fig["fleet"])
    fig["anatomy"] = os.path.join(a.out, "fig-collision-anatomy.png")
    outputs["anatomy"] = anatomy.section(doc, con, camp["id"], fig["anatomy"])

    others = sorted({e for (_, e, _) in metrics} - {"mix", "level0"})
    for env in others:
        pols = sorted({p for (p, e, _) in metrics if e == env})
        doc.h(2, f"Other environment: {env}")
        for metric in ["collision", "lane_changes", "mpge", "speed"]:
            doc.h(3, f"{figs.metric_label(metric)}, vs {env}")
            figure_table(doc, metrics, [(p, env, None, "") for p in pols], metric)

    doc.h(2, "Points drawn per figure")
    doc.table(["figure", "points"], [[k, v] for k, v in outputs.items()])
    provenance(doc, con, camp, a.db)
    if missing:
        doc.h(2, "Missing cells")
        doc.table(["policy", "environment", "n_c", "episodes stored", "planned"],
                  [[c["policy"], c["environment"], c["cars"], c["stored"], c["planned"]]
                   for c in missing])
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write(doc.markdown())
    with open(os.path.join(a.out, "report.html"), "w") as f:
        f.write(doc.html(title))
    print(f"report: {os.path.join(a.out, 'report.md')} and report.html, "
          f"{len(metrics)} cells with episodes, {len(missing)} incomplete; findings: " +
          ", ".join(f"{i} {v}" for i, _, _, _, v in results))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
