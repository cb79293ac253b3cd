#!/usr/bin/python3
"""A highway3 ring of another circumference, for sensitivity studies of the [chosen] 500 m.

    tools/make_ring.py LENGTH_M OUTDIR

Writes OUTDIR/ring.nod.xml, ring.edg.xml, ring.con.xml (the geometry of
sumo_scenarios/highway3: four quarter-circle edges e0..e3 of 3 lanes, 3.6 m wide, the middle lane
on the circle), builds OUTDIR/ring.net.xml with netconvert and the options of
tools/make-network.sh, and writes OUTDIR/scenario.sumocfg with a copy of the shipped vehicle
types. The shipped network itself is made by tools/make-network.sh, not by this script.
"""
import math
import pathlib
import shutil
import subprocess
import sys

CENTRE = 200.0  # the shipped ring's centre is (200, 200)
HALF_ROAD = 7.0  # node shapes run across the road: 7 m either side of the middle lane


def point(radius: float, angle: float) -> tuple[float, float]:
    return CENTRE + radius * math.cos(angle), CENTRE + radius * math.sin(angle)


def fmt(p: tuple[float, float]) -> str:
    return f"{p[0]:.4f},{p[1]:.4f}"


def write_sources(length: float, out: pathlib.Path) -> None:
    radius = length / (2 * math.pi)
    head = (f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- ring of circumference {length:.1f} m by '
            f'tools/make_ring.py (sensitivity study) -->\n')
    nodes = [head, "<nodes>\n"]
    for i in range(4):
        a = i * math.pi / 2
        inner, outer = point(radius - HALF_ROAD, a), point(radius + HALF_ROAD, a)
        nodes.append(f'    <node id="n{i}" x="{point(radius, a)[0]:.4f}" y="{point(radius, a)[1]:.4f}" '
                     f'type="priority" shape="{fmt(inner)} {fmt(outer)}"/>\n')
    nodes.append("</nodes>\n")
    edges = [head, "<edges>\n"]
    for i in range(4):
        shape = " ".join(fmt(point(radius, (i + k / 32) * math.pi / 2)) for k in range(33))
        edges.append(f'    <edge id="e{i}" from="n{i}" to="n{(i + 1) % 4}" priority="1" numLanes="3" '
                     f'speed="40.00" width="3.60" length="{length / 4:.2f}" spreadType="center" '
                     f'shape="{shape}"/>\n')
    edges.append("</edges>\n")
    cons = [head, "<connections>\n"]
    for i in range(4):
        for lane in range(3):
            cons.append(f'    <connection from="e{i}" to="e{(i + 1) % 4}" fromLane="{lane}" '
                        f'toLane="{lane}"/>\n')
    cons.append("</connections>\n")
    (out / "ring.nod.xml").write_text("".join(nodes))
    (out / "ring.edg.xml").write_text("".join(edges))
    (out / "ring.con.xml").write_text("".join(cons))


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        length = float(sys.argv[1])
    except ValueError:
        print(f"make_ring: LENGTH_M: expected a number of metres, found '{sys.argv[1]}'", file=sys.stderr)
        return 2
    if not 100 <= length <= 100000:
        print(f"make_ring: LENGTH_M: expected 100 to 100000 m, found {length}", file=sys.stderr)
        return 2
    out = pathlib.Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    write_sources(length, out)
    result = subprocess.run(
        ["netconvert", "--node-files", "ring.nod.xml", "--edge-files", "ring.edg.xml",
         "--connection-files", "ring.con.xml", "--no-internal-links", "true",
         "--no-turnarounds", "true", "--offset.disable-normalization", "true",
         "--output-file", "ring.net.xml"], cwd=out, capture_output=True, text=True)
    if result.returncode != 0:
        print(result.stdout + result.stderr, file=sys.stderr)
        print(f"make_ring: netconvert failed in {out}", file=sys.stderr)
        return 1
    scenario = pathlib.Path(__file__).resolve().parent.parent / "sumo_scenarios" / "highway3"
    shutil.copyfile(scenario / "vehicles.rou.xml", out / "vehicles.rou.xml")
    shutil.copyfile(scenario / "scenario.sumocfg", out / "scenario.sumocfg")
    print(f"make_ring: wrote {out}/scenario.sumocfg ({length:.1f} m ring)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
