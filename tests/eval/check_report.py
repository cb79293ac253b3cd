#!/usr/bin/python3
"""Checks a report of the quick campaign (4 densities, the paper's policies and environments):
every file exists, every figure has all its points, the findings section has its five findings,
and the completeness statement is right.

    check_report.py DIR (--complete | --missing N)
"""
import argparse
import os
import re
import sys

# Points per figure for the quick campaign: 4 densities.
DENSITIES = 4
EXPECTED = {
    "1.4": 4 * DENSITIES * 4,            # 3 AV policies and AV w/ e + add-on x 4 panels
    # level-0/1/2 and AV w/ e, two environments, + level-1 w/ filter and w/ add-on
    "1.5": 4 * DENSITIES * 2 + 2 * DENSITIES,
    "1.6": 4 * 2 * DENSITIES * 2,        # 4 policies x 2 environments x 2 panels
}
FILES = ["report.md", "report.html", "fig-1.3-training-reward.png",
         "fig-1.4-av-policies-vs-mix.png", "fig-1.5-collision-rates.png",
         "fig-1.6-lane-changes-and-speed.png"]


def fail(msg):
    print("check_report: " + msg, file=sys.stderr)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--complete", action="store_true")
    ap.add_argument("--missing", type=int)
    a = ap.parse_args()
    for f in FILES:
        p = os.path.join(a.dir, f)
        if not os.path.isfile(p) or os.path.getsize(p) == 0:
            fail(f"{p}: missing or empty")
    md = open(os.path.join(a.dir, "report.md")).read()
    points = dict(re.findall(r"^\| (1\.[3-6]) \| (\d+) \|$", md, re.M))
    if int(points.get("1.3", 0)) <= 0:
        fail("Fig. 1.3 has no points (training curves)")
    for fig, n in EXPECTED.items():
        if int(points.get(fig, -1)) != n:
            fail(f"Fig. {fig}: {points.get(fig)} points drawn, expected {n}")
    if "## The paper's five findings" not in md:
        fail("no findings section")
    verdicts = re.findall(r"^### Finding (\d): (.+)$", md, re.M)
    if [int(v[0]) for v in verdicts] != [1, 2, 3, 4, 5]:
        fail(f"findings {verdicts}")
    for _, v in verdicts:
        if v not in ("holds", "does not hold", "not evaluated (cells missing)"):
            fail(f"verdict '{v}'")
    if md.count("**Rule**") != 5:
        fail("every finding states its rule")
    html = open(os.path.join(a.dir, "report.html")).read()
    if html.count("data:image/png;base64,") != 6:
        fail("the HTML embeds the six figures (1.3-1.6, the fleet's and the collision anatomy's)")
    why = md.split("## Why the ego collides")
    if len(why) != 2 or "fig-collision-anatomy.png" not in why[1].split("\n## ")[0]:
        fail("the section on why the ego collides, with its figure")
    if ": mostly " not in why[1].split("\n## ")[0]:
        fail("a sentence per policy naming its main cause of collisions")
    fleet = md.split("## The fleet's energy")
    if len(fleet) != 2 or "fig-fleet-mpge.png" not in fleet[1].split("\n## ")[0]:
        fail("the fleet's section with its figure")
    if "### What the ego's policy costs or saves the cars, against AV w/ e" not in fleet[1]:
        fail("the fleet's paired comparison against AV w/ e")
    if not os.path.exists(os.path.join(a.dir, "fig-fleet-mpge.png")):
        fail("fig-fleet-mpge.png")
    balance = md.split("## Energy balance and the traction limit")
    if len(balance) != 2 or "**0 violating vehicle-steps**" not in balance[1].split("\n## ")[0]:
        fail("the energy balance's section, with no violating step (the default world)")
    addon = md.split("## The safety add-on beside the filter")
    if len(addon) != 2 or addon[1].split("\n## ")[0].count("### ") != 2:
        fail("no add-on section with its two tables (AV w/ e and level-1 vs mix)")
    if "## Provenance" not in md or "policy" not in md.split("## Provenance")[1]:
        fail("no provenance of the policy files")
    if a.complete and ("Complete campaign" not in md or "## Missing cells" in md):
        fail("a complete campaign is reported as partial")
    if a.missing is not None:
        if "**Partial campaign**" not in md:
            fail("a partial campaign is not said to be partial")
        rows = md.split("## Missing cells")[1].strip().splitlines()[2:]
        if len(rows) != a.missing:
            fail(f"{len(rows)} missing cells listed, expected {a.missing}")
    print(f"check_report: {a.dir}: ok ({len(verdicts)} findings, points {points})")


if __name__ == "__main__":
    main()
