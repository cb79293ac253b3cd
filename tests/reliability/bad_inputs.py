#!/usr/bin/python3
"""Bad inputs to the real ecosim binary: each must be refused with the right exit code and message,
and must leave the results database it was pointed at as it was.

Every row of CASES breaks one thing: a file written into a fresh directory (a copy of the shipped
scenario sumo_scenarios/highway3 or of its experiment.yaml with one thing broken, a truncated policy
file, a cycle CSV, ...), or one command-line option. The case's results database is a copy of a
small database made once per suite run (`ecosim run ... --episodes 2 --record none`). After the
command the suite checks:
  - the exit code and a fragment of stderr;
  - the database: `pragma integrity_check` is ok, every table has the row count it had, and
    (mode "bytes", the default) the file is byte-identical: input errors are found before the
    database is opened for writing.

Rows with an `issue12`, `issue19` or `issue33` field are the defects issue 12, 19 or 33 lists (its item numbers or
letters), fixed since; they are printed in a section of their own and count like the others. A row with `known` is a defect
still open: it is expected to fail, and fails the suite once it passes, until the row is updated.

As root, cases that need file permissions (read-only database, read-only directory) run the binary
as user and group 65534 (nobody), since root ignores mode 0444.

    /usr/bin/python3 tests/reliability/bad_inputs.py [--ecosim PATH] [--only NAME]... [--keep]

Exit 0 when every case passes, 1 otherwise, 2 when the suite could not set itself up.
"""
import argparse
import hashlib
import os
import pathlib
import re
import shutil
import sqlite3
import stat
import subprocess
import sys
import tempfile
import time

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENARIO_DIR = REPO / "sumo_scenarios" / "highway3"
SCENARIO = SCENARIO_DIR / "scenario.sumocfg"
LEVEL0_EXPERIMENT = REPO / "tests" / "data" / "level0-experiment.yaml"
EGO_POLICY = REPO / "policies" / "av_with_e.policy"
NOBODY = 65534
SMALL = ["--episodes", "2", "--episode-steps", "20", "--record", "none", "--quiet"]
RUN = ["run", "{scn}", "--out", "{db}"]


# ---- files the cases write ----------------------------------------------------------------------

def absolute_experiment_text(extra="", replace=()):
    """The shipped experiment.yaml with its relative paths made absolute, `replace` applied (pairs
    of regular expression and replacement, each must match) and `extra` appended."""
    text = (SCENARIO_DIR / "experiment.yaml").read_text()
    text = text.replace("../../", f"{REPO}/")
    for pattern, new in replace:
        text, n = re.subn(pattern, new, text, flags=re.M)
        if n == 0:
            raise RuntimeError(f"experiment.yaml: no match for {pattern!r}")
    return text + extra


def pack_of_one_cell(case_dir):
    """The shipped vehicle with a pack of one cell in series: far too little for its motor."""
    out = case_dir / "vehicle"
    shutil.copytree(REPO / "data/vehicles/leaf40", out)
    text = (out / "vehicle.yaml").read_text()
    (out / "vehicle.yaml").write_text(text.replace("cells_series: 96", "cells_series: 1"))


def vehicle_of_negative_mass(case_dir):
    """The shipped vehicle with a mass of -5 kg."""
    out = case_dir / "vehicle"
    shutil.copytree(REPO / "data/vehicles/leaf40", out)
    text = (out / "vehicle.yaml").read_text()
    (out / "vehicle.yaml").write_text(re.sub(r"(?m)^mass_kg: .*$", "mass_kg: -5", text))


def write_experiment(extra="", replace=()):
    def setup(d):
        (d / "exp.yaml").write_text(absolute_experiment_text(extra, replace))
    return setup


def copy_scenario(d):
    """d/highway3: the shipped scenario, its experiment.yaml with absolute paths."""
    dst = d / "highway3"
    shutil.copytree(SCENARIO_DIR, dst)
    (dst / "experiment.yaml").write_text(absolute_experiment_text())
    return dst


def two_lane_network(d):
    """The copy's ring with lane 2 of every edge removed (a valid 2-lane SUMO network)."""
    net = copy_scenario(d) / "ring.net.xml"
    text = net.read_text()
    text = re.sub(r'\n\s*<lane id="e\d_2"[^\n]*/>', "", text)
    text = re.sub(r'\n\s*<connection [^\n]*fromLane="2"[^\n]*/>', "", text)
    text = re.sub(r'\n\s*<request index="2"[^\n]*/>', "", text)
    text = re.sub(r' e\d_2"', '"', text)
    text = text.replace('response="000" foes="000"', 'response="00" foes="00"')
    net.write_text(text)


def network_with_internal_lanes(d):
    """The copy's ring rebuilt by netconvert from the shipped sources without
    --no-internal-links: junction-internal lanes, on which SUMO 1.15 aborts."""
    dst = copy_scenario(d)
    subprocess.run(["netconvert", "--node-files", "ring.nod.xml", "--edge-files", "ring.edg.xml",
                    "--connection-files", "ring.con.xml", "--no-turnarounds", "true",
                    "--offset.disable-normalization", "true", "--output-file", "ring.net.xml"],
                   cwd=dst, check=True, capture_output=True,
                   env=dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo")))


def routes_with(element):
    """The copy's route file with `element` (a vehicle or a flow) added after the vehicle types."""
    def setup(d):
        routes = copy_scenario(d) / "vehicles.rou.xml"
        routes.write_text(routes.read_text().replace(
            "</routes>", f'    <route id="r" edges="e0 e1"/>\n    {element}\n</routes>'))
    return setup


def sumocfg_not_xml(d):
    (copy_scenario(d) / "scenario.sumocfg").write_text("this is not XML\n")


def truncated_policy(d):
    data = EGO_POLICY.read_bytes()
    (d / "trunc.policy").write_bytes(data[: len(data) // 2])
    write_experiment(replace=[(r"^  policy: \S+", "  policy: trunc.policy")])(d)


def cycle_with_huge_speed(d):
    (d / "huge.csv").write_text("time_s,speed_mps\n0,0\n1,10\n2,1e30\n3,0\n")


def not_a_database(d):
    (d / "db.db").write_text("hello, this is a text file and not a database\n" * 20)


def foreign_database(d):
    con = sqlite3.connect(d / "db.db")
    con.execute("CREATE TABLE foo (x)")
    con.execute("INSERT INTO foo VALUES (1), (2)")
    con.commit()
    con.close()


def newer_database(d):
    """An ecosim database as a newer ecosim would leave it: tables, and a schema version beyond
    this one's."""
    con = sqlite3.connect(d / "db.db")
    con.execute("CREATE TABLE runs (run_id INTEGER PRIMARY KEY)")
    con.execute("PRAGMA user_version = 99")
    con.commit()
    con.close()


def vehicle_ocv_in_percent(d):
    """A copy of the shipped vehicle whose OCV map has its SOC in percent, and an experiment that
    drives it."""
    shutil.copytree(REPO / "data" / "vehicles" / "leaf40", d / "veh")
    (d / "veh" / "battery_cell_ocv_ptbs_datasheet.csv").write_text(
        "soc,ocv_v\n0,3.0\n50,3.7\n100,4.1\n")
    write_experiment(replace=[(r"^  vehicle: \S+", f"  vehicle: {d}/veh/vehicle.yaml")])(d)


def campaign_with_unknown_key(d):
    (d / "campaign.yaml").write_text(
        f"name: tiny\nscenario: {SCENARIO}\nexperiment: {LEVEL0_EXPERIMENT}\n"
        "episodes_per_cell: 2\nepisode_steps: 20\ncars: [0, 5]\nbogus: 1\n"
        "policies: {a: level0}\n"
        "environments: {level0: {mix: {level0: 1, level1: 0, level2: 0}}}\n"
        "cells: [{policies: [a], environments: [level0]}]\n")


def training_with_read_only_policy_dir(d):
    """A 2-episode copy of policies/level1.train.yaml whose policy and checkpoint go to d/ro, a
    directory its user may not write (the case runs as user 65534), curves into the case's db."""
    text = (REPO / "policies" / "level1.train.yaml").read_text()
    text = re.sub(r"^scenario: .*$", f"scenario: {SCENARIO}", text, flags=re.M)
    text = re.sub(r"^  vehicle: .*$", f"  vehicle: {REPO}/data/vehicles/leaf40/vehicle.yaml", text,
                  flags=re.M)
    text = re.sub(r"^  out: .*$", f"  out: {d}/db.db", text, flags=re.M)
    text = re.sub(r"^  policy: level1.policy", f"  policy: {d}/ro/level1.policy", text, flags=re.M)
    (d / "ro").mkdir()
    os.chmod(d / "ro", 0o555)
    (d / "train.yaml").write_text(text)


def training_with(policy=None, checkpoint=None, addon=None):
    """A 2-episode copy of policies/level1.train.yaml with curves into the case's db and the
    policy (and checkpoint) paths given ({d} is the case's directory), and `ego.addon`."""
    def setup(d):
        text = (REPO / "policies" / "level1.train.yaml").read_text()
        text = re.sub(r"^scenario: .*$", f"scenario: {SCENARIO}", text, flags=re.M)
        text = re.sub(r"^  vehicle: .*$", f"  vehicle: {REPO}/data/vehicles/leaf40/vehicle.yaml" +
                      (f"\n  addon: {addon}" if addon else ""), text, flags=re.M)
        text = re.sub(r"^  out: .*$", f"  out: {d}/db.db", text, flags=re.M)
        text = re.sub(r"^  policy: level1.policy",
                      f"  policy: {str(policy).format(d=d)}" +
                      (f"\n  checkpoint: {str(checkpoint).format(d=d)}" if checkpoint else ""),
                      text, flags=re.M)
        (d / "train.yaml").write_text(text)
    return setup


def tiny_campaign(d, experiment=LEVEL0_EXPERIMENT, cars="[0]", episodes=1, scenario=SCENARIO):
    """A campaign of one policy in one environment, episodes of 20 steps, into the case's db."""
    (d / "c.yaml").write_text(
        f"name: tiny\nscenario: {scenario}\nexperiment: {experiment}\nseed: 1\n"
        f"episodes_per_cell: {episodes}\nepisode_steps: 20\ncars: {cars}\npolicies: {{l0: level0}}\n"
        "environments: {e: {mix: {level0: 1, level1: 0, level2: 0}}}\n"
        "cells:\n  - {policies: [l0], environments: [e]}\n"
        "checks:\n  - {name: none, policy: l0, environment: e, cars: 0, metric: lane_changes, "
        "statistic: estimate, max: 0}\n"
        f"record: {{steps: none, out: {d}/db.db}}\n")


def campaign_on_a_copy(d):
    """The tiny campaign on the case's copy of the scenario."""
    tiny_campaign(d, scenario=copy_scenario(d) / "scenario.sumocfg")


def campaign_over_capacity(d):
    """A campaign whose densest cell (93 cars) does not fit with 100 m gaps (47 do)."""
    write_experiment(replace=[(r"^  min_gap_m: 10 ", "  min_gap_m: 100 ")])(d)
    tiny_campaign(d, experiment=d / "exp.yaml", cars="[0, 93]", episodes=2)


def symlink_loop(name):
    """d/<name>: a symbolic link to itself."""
    def setup(d):
        os.symlink(name, d / name)
    return setup


def fifo(name):
    """d/<name>: a named pipe (opening it to read would wait for a writer forever)."""
    def setup(d):
        os.mkfifo(d / name)
    return setup


def ego_policy_at(path, make=None):
    """An experiment whose ego policy is `path` ({d} the case's directory), made by `make`."""
    def setup(d):
        if make:
            make(d)
        write_experiment(replace=[(r"^  policy: \S+", f"  policy: {path.format(d=d)}")])(d)
    return setup


def text_file(d):
    (d / "t.txt").write_text("a text file, not a results database\n")


def altered_copy_of_base(*sql):
    """d/db.db: the base template with `sql` applied (foreign keys off), as a hand edit would."""
    def setup(d):
        shutil.copyfile(d.parent / "base.db", d / "db.db")
        con = sqlite3.connect(d / "db.db")
        con.execute("PRAGMA foreign_keys = OFF")
        for statement in sql:
            con.execute(statement)
        con.commit()
        con.close()
    return setup


RUN_COLUMNS = ("kind, run_key, command_line, config_text, ecosim_version, git_revision, "
               "sumo_version, seed, started_at")


# ---- the table ----------------------------------------------------------------------------------
# name, setup(d) or None, argv (placeholders: {ecosim} is implied; {scn} shipped scenario, {dir}
# the case's directory, {<db>} a database of `dbs`), code (int or tuple), err (a fragment, a tuple of alternatives, or a
# dict code -> fragment), dbs ({placeholder: template}, template "base", "other", "rec60" or "own":
# written by setup), unchanged ("bytes", "rows", "integrity", or a dict code -> mode), journal
# (the journal_mode the database must still have), absent (paths that must not exist after),
# unprivileged, issue12 or issue19, runs_same (the `runs` row count must not change).
BASE = {"db": "base"}
CASES = [
    dict(name="missing_scenario", argv=["run", "{dir}/nosuch.sumocfg", "--out", "{db}"] + SMALL,
         code=2, err="File does not exist", dbs=BASE),
    dict(name="two_lane_network", setup=two_lane_network,
         argv=["run", "{dir}/highway3/scenario.sumocfg", "--out", "{db}"] + SMALL, code=2,
         err="found edge 'e0' with 2 lanes", dbs=BASE, unchanged="integrity"),
    dict(name="sumocfg_not_xml", setup=sumocfg_not_xml,
         argv=["run", "{dir}/highway3/scenario.sumocfg", "--out", "{db}"] + SMALL, code=2,
         err="scenario.sumocfg: expected a SUMO configuration (XML), found", dbs=BASE),
    dict(name="yaml_unknown_key", setup=write_experiment("bogus_key: 1\n"),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2,
         err="found unknown key 'bogus_key'", dbs=BASE),
    dict(name="yaml_malformed", setup=write_experiment("traffic: {cars: 25\n"),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2, err="expected valid YAML",
         dbs=BASE),
    dict(name="yaml_wrong_type", setup=write_experiment(replace=[(r"^episodes: 10", "episodes: ten")]),
         argv=RUN + ["--config", "{dir}/exp.yaml"], code=2,
         err="episodes: expected a whole number in [1, 2147483647], found 'ten'", dbs=BASE),
    dict(name="truncated_ego_policy", setup=truncated_policy,
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2, err="truncated or corrupt",
         dbs=BASE),
    dict(name="missing_ego_policy",
         setup=write_experiment(replace=[(r"^  policy: \S+", "  policy: missing.policy")]),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2,
         err="ego.policy: expected a policy", dbs=BASE),
    dict(name="read_only_database", setup=lambda d: os.chmod(d / "db.db", 0o444),
         argv=RUN + SMALL, code=1, err="{db}", dbs=BASE, unprivileged=True),
    dict(name="record_unknown_value", argv=RUN + ["--record", "bogus", "--episodes", "2"], code=2,
         err="--record", dbs=BASE),
    dict(name="shard_3_of_2", argv=RUN + SMALL + ["--shard", "3/2"], code=2,
         err="--shard: expected I/N", dbs=BASE),
    dict(name="episodes_0", argv=RUN + ["--episodes", "0"], code=2,
         err="--episodes: expected a whole number in [1, 2147483647]", dbs=BASE),
    dict(name="workers_0", argv=RUN + SMALL + ["--workers", "0"], code=2,
         err="--workers: expected a whole number", dbs=BASE),
    dict(name="eval_campaign_unknown_key", setup=campaign_with_unknown_key,
         argv=["eval", "{dir}/campaign.yaml", "--out", "{db}", "--quiet"], code=2,
         err="found unknown key 'bogus'", dbs=BASE),
    dict(name="merge_different_configurations",
         argv=["merge", "{dir}/merged.db", "{in1}", "{in2}"], code=2,
         err="not shards of one command", dbs={"in1": "base", "in2": "other"},
         absent=["{dir}/merged.db"]),
    # ---- issue 12: defects being fixed now ----
    dict(name="yaml_episodes_2_pow_32_plus_1", issue12="2",
         setup=write_experiment(replace=[(r"^episodes: 10", "episodes: 4294967297")]),
         argv=RUN + ["--config", "{dir}/exp.yaml", "--episode-steps", "20", "--record", "none"],
         code=2, err="episodes: expected a whole number in [1, 2147483647]", dbs=BASE),
    dict(name="option_episodes_2_pow_32_plus_1", issue12="2",
         argv=RUN + ["--episodes", "4294967297", "--episode-steps", "20", "--record", "none"],
         code=2, err="--episodes: expected a whole number in [1, 2147483647]", dbs=BASE),
    dict(name="seed_negative", issue12="10", argv=RUN + SMALL + ["--seed", "-1"], code=2,
         err="--seed: expected a whole number", dbs=BASE),
    dict(name="cars_trailing_garbage", issue12="10", argv=RUN + SMALL + ["--cars", "21-30x"],
         code=2, err="--cars", dbs=BASE),
    dict(name="yaml_duplicate_key", issue12="10", setup=write_experiment("seed: 2\n"),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2, err="expected each key once",
         dbs=BASE),
    # Issue 33 D and E: an alias bomb in a configuration (10 levels of 10) stops at once, and a
    # --set value with a key twice is refused as in a file.
    dict(name="yaml_alias_bomb", issue33="D",
         setup=write_experiment("bomb: &a0 [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
             f"bomb{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]\n" for i in range(1, 11))),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2,
         err="expected at most 100000 values, found more once its aliases are followed", dbs=BASE),
    dict(name="set_duplicate_key", issue33="E",
         argv=RUN + SMALL + ["--set", "traffic={cars: 5, cars: 6}"], code=2,
         err="traffic.cars: expected each key once", dbs=BASE),
    # Issue 33 L: a car's vehicle file whose pack cannot feed its motor stops the run before work.
    dict(name="fleet_vehicle_pack_too_small", issue33="L", setup=pack_of_one_cell,
         argv=RUN + SMALL + ["--set", "fleet.vehicles.level1={dir}/vehicle/vehicle.yaml"], code=2,
         err="fleet.vehicles.level1: ", dbs=BASE, unchanged="rows"),
    # Issue 33 M: a broken car vehicle file in a training (the cars' vehicles are its inputs since
    # issue 30) is refused before work, as in a run.
    dict(name="train_fleet_vehicle_negative_mass", issue33="M", setup=vehicle_of_negative_mass,
         argv=["train", str(REPO / "policies/level1.train.yaml"), "--episodes", "2", "--quiet",
               "--set", "record.out={dir}/t.db", "--set", "training.policy={dir}/t.policy",
               "--set", "fleet.vehicles.level0={dir}/vehicle/vehicle.yaml"], code=2,
         err="fleet.vehicles.level0: "),
    dict(name="cycle_soc_nan", issue12="10", argv=["cycle", "udds", "--soc", "nan"], code=2,
         err="--soc: expected a number"),
    dict(name="cycle_speed_1e30", issue12="10", setup=cycle_with_huge_speed,
         argv=["cycle", "{dir}/huge.csv", "--out", "{db}"], code=2, err="speed", dbs=BASE),
    dict(name="out_not_sqlite", issue12="10", setup=not_a_database, argv=RUN + SMALL, code=2,
         err="not an SQLite database", dbs={"db": "own"}),
    dict(name="out_foreign_schema", issue12="10", setup=foreign_database, argv=RUN + SMALL,
         code=2, err="{db}", dbs={"db": "own"}, journal="delete"),
    # Issue 19 A: no output may be an input or another output of the same command.
    dict(name="train_policy_is_the_curves_db", issue19="A",
         setup=training_with(policy="{d}/db.db"), argv=["train", "{dir}/train.yaml", "--quiet"],
         code=2, err="record.out ({db}) and training.policy ({db}) are the same file", dbs=BASE),
    dict(name="train_checkpoint_is_the_policy", issue19="A",
         setup=training_with(policy="{d}/p.policy", checkpoint="{d}/p.policy"),
         argv=["train", "{dir}/train.yaml", "--quiet"], code=2,
         err="training.policy ({dir}/p.policy) and training.checkpoint ({dir}/p.policy) are the "
             "same file", dbs=BASE, absent=["{dir}/p.policy"]),
    dict(name="eval_junit_is_the_database", issue19="A", setup=tiny_campaign,
         argv=["eval", "{dir}/c.yaml", "--check", "--junit", "{db}", "--quiet"], code=2,
         err="record.out ({db}) and --junit ({db}) are the same file", dbs=BASE),
    dict(name="merge_out_is_an_input", argv=["merge", "{db}", "{db}"], code=2,
         err="is the output database too", dbs=BASE),
    dict(name="eval_out_is_the_network", issue19="A", setup=campaign_on_a_copy,
         argv=["eval", "{dir}/c.yaml", "--out", "{dir}/highway3/ring.net.xml", "--quiet"],
         code=2, err="--out ({dir}/highway3/ring.net.xml) and input scenario:1", dbs=BASE),
    dict(name="run_out_is_the_scenario", issue19="A", setup=copy_scenario,
         argv=["run", "{dir}/highway3/scenario.sumocfg", "--out",
               "{dir}/highway3/ring.net.xml"] + SMALL, code=2,
         err="are the same file", dbs=BASE),
    # Issue 19 B: the capacity was checked after episodes ran, blaming the experiment's key.
    dict(name="eval_cars_over_capacity", issue19="B", setup=campaign_over_capacity,
         argv=["eval", "{dir}/c.yaml", "--quiet"], code=2,
         err="c.yaml: cars: expected at most 56 cars", dbs=BASE, unchanged="rows",
         runs_same=True),
    # Issue 19 E: it passed the ring check and failed after an episode with an unfinished run.
    dict(name="network_with_internal_lanes", issue19="E", setup=network_with_internal_lanes,
         argv=["run", "{dir}/highway3/scenario.sumocfg", "--out", "{db}"] + SMALL, code=2,
         err="expected a network without junction-internal lanes", dbs=BASE, unchanged="rows",
         runs_same=True),
    # Issue 19 I: vehicles or flows in the route files failed mid-run with an empty run row.
    dict(name="routes_with_a_vehicle", issue19="I",
         setup=routes_with('<vehicle id="car0" type="car" route="r" depart="0"/>'),
         argv=["run", "{dir}/highway3/scenario.sumocfg", "--out", "{db}"] + SMALL, code=2,
         err="found vehicles or flows to insert", dbs=BASE, unchanged="rows", runs_same=True),
    dict(name="routes_with_a_flow", issue19="I",
         setup=routes_with('<flow id="f" type="car" route="r" begin="0" end="100" number="5"/>'),
         argv=["run", "{dir}/highway3/scenario.sumocfg", "--out", "{db}"] + SMALL, code=2,
         err="found vehicles or flows to insert", dbs=BASE, unchanged="rows", runs_same=True),
    # Issue 19 F: it ran with every SOC beyond the map's second point, without a diagnostic.
    dict(name="vehicle_ocv_soc_in_percent", issue19="F", setup=vehicle_ocv_in_percent,
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2,
         err="battery_cell_ocv_ptbs_datasheet.csv:3: soc: expected a value in [0, 1], found 50",
         dbs=BASE),
    # Issue 19 H: refused before its bytes change (it was switched to WAL, then refused, exit 1).
    dict(name="out_newer_schema", issue19="H", setup=newer_database, argv=RUN + SMALL,
         code=2, err="found version 99 (written by a newer ecosim)", dbs={"db": "own"},
         journal="delete"),
    # Issue 19, smaller: what is not a regular file is refused (a loop threw a raw filesystem
    # error, exit 1; a FIFO hung; /dev/zero ended in std::bad_alloc).
    dict(name="config_symlink_loop", issue19="smaller", setup=symlink_loop("loop.yaml"),
         argv=RUN + ["--config", "{dir}/loop.yaml"] + SMALL, code=2,
         err="Too many levels of symbolic links", dbs=BASE),
    dict(name="ego_policy_symlink_loop", issue19="smaller",
         setup=ego_policy_at("{d}/loop.policy", symlink_loop("loop.policy")),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2,
         err="Too many levels of symbolic links", dbs=BASE),
    dict(name="ego_policy_fifo", issue19="smaller",
         setup=ego_policy_at("{d}/p.fifo", fifo("p.fifo")),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2,
         err="p.fifo: expected a regular file, found a FIFO", dbs=BASE),
    dict(name="ego_policy_dev_zero", issue19="smaller", setup=ego_policy_at("/dev/zero"),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL, code=2,
         err="/dev/zero: expected a regular file, found a character device", dbs=BASE),
    dict(name="out_fifo", issue19="smaller", setup=fifo("out.fifo"),
         argv=["run", "{scn}", "--out", "{dir}/out.fifo"] + SMALL, code=2,
         err="expected a regular file (record.out), found a FIFO"),
    dict(name="episodes_fifo", issue19="smaller", setup=fifo("db.fifo"),
         argv=["episodes", "{dir}/db.fifo"], code=2,
         err="expected a regular file (a results database), found a FIFO"),
    # Issue 19, smaller: merge's inputs that are not shards of one command, said so.
    dict(name="merge_text_file", issue19="smaller", setup=text_file,
         argv=["merge", "{dir}/m.db", "{dir}/t.txt"], code=2,
         err="t.txt: expected a results database (SQLite), found a file that is not an SQLite",
         absent=["{dir}/m.db"]),
    dict(name="merge_orphaned_episode", issue19="smaller",
         setup=altered_copy_of_base("DELETE FROM runs"),
         argv=["merge", "{dir}/m.db", "{db}"], code=2,
         err="which is not in its runs table", dbs={"db": "own"}, absent=["{dir}/m.db"]),
    dict(name="merge_duplicated_run", issue19="smaller",
         setup=altered_copy_of_base(f"INSERT INTO runs ({RUN_COLUMNS}) SELECT {RUN_COLUMNS} "
                                    "FROM runs"),
         argv=["merge", "{dir}/m.db", "{db}"], code=2,
         err="have the same identity", dbs={"db": "own"}, absent=["{dir}/m.db"]),
    dict(name="merge_shards_disagree_on_episodes", issue19="smaller",
         argv=["merge", "{dir}/m.db", "{s0}", "{s1}"], code=2,
         err="asks for 4 episodes per cell", dbs={"s0": "shard0of2", "s1": "shard1of2x"},
         absent=["{dir}/m.db"]),
    # Issue 19, smaller: a column dropped by hand failed at the first insert, after the run row.
    dict(name="out_with_a_dropped_column", issue19="smaller",
         setup=altered_copy_of_base("DROP VIEW cell_metrics", "DROP VIEW cell_sums",
                                    "DROP VIEW cell_episodes",
                                    "ALTER TABLE episodes DROP COLUMN mpge"),
         argv=RUN + SMALL + ["--seed", "3"], code=2, err="column episodes.mpge, found none",
         dbs={"db": "own"}, runs_same=True),
    # Issue 20: the safety add-on wraps the ego of run and eval; a learner is not trained with it.
    dict(name="train_with_the_addon", setup=training_with(policy="{d}/p.policy",
                                                          addon="return_to_lane"),
         argv=["train", "{dir}/train.yaml", "--quiet"], code=2,
         err="ego.addon: expected none in a training", dbs=BASE, unchanged="rows", runs_same=True,
         absent=["{dir}/p.policy"]),
    # Item 10 was fixed by making long episodes run (routes as long as the episode, commit a17dea6)
    # and bounding episode_steps to 86400: 1200 steps now succeed, 86401 are refused.
    dict(name="episode_steps_1200_runs", issue12="4",
         argv=RUN + ["--episodes", "2", "--episode-steps", "1200", "--record", "none", "--quiet"],
         code=0, err=None, dbs=BASE, unchanged="integrity"),
    dict(name="episode_steps_86401", issue12="4",
         argv=RUN + ["--episodes", "2", "--episode-steps", "86401", "--record", "none", "--quiet"],
         code=2, err="--episode-steps: expected a whole number in [1, 86400]", dbs=BASE),
    dict(name="cars_50_72", issue12="5",
         argv=RUN + ["--episodes", "30", "--episode-steps", "2", "--record", "none", "--quiet",
                     "--cars", "50-72"], code=0, dbs=BASE, unchanged="integrity"),
    # The 2100 m ring holds 392 cars at 10 m gaps, beyond --cars' 200: at 100 m, 3 x 19 - 1 = 56.
    dict(name="cars_over_capacity", issue12="5",
         setup=write_experiment(replace=[(r"^  min_gap_m: 10 ", "  min_gap_m: 100 ")]),
         argv=RUN + ["--config", "{dir}/exp.yaml"] + SMALL + ["--cars", "57"], code=2,
         err="traffic.cars: expected at most 56 cars", dbs=BASE),
    dict(name="replay_begin_past_end", issue12="10",
         argv=["replay", "{db}", "--episode", "0", "--begin", "500", "--headless", "--delay", "0"],
         code=2, err="--begin", dbs={"db": "rec60"}),
    dict(name="train_policy_dir_read_only", issue12="9", setup=training_with_read_only_policy_dir,
         argv=["train", "{dir}/train.yaml", "--episodes", "2", "--quiet"], code=1,
         err=("cannot write the policy file", "Permission denied"), dbs=BASE, unprivileged=True),
    dict(name="two_lane_network_no_run_row", issue12="8", setup=two_lane_network,
         argv=["run", "{dir}/highway3/scenario.sumocfg", "--out", "{db}"] + SMALL, code=2,
         err="2 lanes", dbs=BASE, unchanged="rows", runs_same=True),
    dict(name="episodes_wal_read_only_dir", issue12="7", setup=lambda d: read_only_dir(d),
         argv=["episodes", "{ro/db}"], code=0, err=None, dbs={"ro/db": "rec60"},
         unprivileged=True),
    dict(name="replay_wal_read_only_dir", issue12="7", setup=lambda d: read_only_dir(d),
         argv=["replay", "{ro/db}", "--episode", "0", "--headless", "--delay", "0"], code=0,
         err=None, dbs={"ro/db": "rec60"}, unprivileged=True),
    # The report (Python) reads as the binary does: the database is read (a run database has no
    # campaign: exit 2 saying so), not refused with "attempt to write a readonly database".
    dict(name="report_wal_read_only_dir", issue12="7", setup=lambda d: read_only_dir(d),
         argv=["report", "{ro/db}", "--out", "{dir}/report"], code=2,
         err="no campaign", dbs={"ro/db": "rec60"}, unprivileged=True),
]


def read_only_dir(d):
    os.chmod(d / "ro" / "db.db", 0o444)
    os.chmod(d / "ro", 0o555)


# ---- databases ----------------------------------------------------------------------------------

def sha256(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


def open_ro(path):
    return sqlite3.connect(f"file:{path}?mode=ro", uri=True)


def db_state(path):
    """Hash, integrity, journal mode and row counts of a database (counts None if it is not one)."""
    state = {"sha": sha256(path), "counts": None, "integrity": None, "journal": None}
    try:
        con = open_ro(path)
        tables = [r[0] for r in con.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name")]
        state["counts"] = {t: con.execute(f'SELECT count(*) FROM "{t}"').fetchone()[0]
                           for t in tables}
        state["integrity"] = con.execute("PRAGMA integrity_check").fetchone()[0]
        state["journal"] = con.execute("PRAGMA journal_mode").fetchone()[0]
        con.close()
    except sqlite3.DatabaseError as e:
        state["error"] = str(e)
    return state


def make_templates(ecosim, root):
    """The small databases the cases copy, made once per suite run."""
    scn = str(SCENARIO)
    made = {
        "base": ["run", scn, "--seed", "1"] + SMALL,
        "other": ["run", scn, "--seed", "2"] + SMALL,
        "rec60": ["run", scn, "--config", str(LEVEL0_EXPERIMENT), "--cars", "3", "--episodes", "1",
                  "--episode-steps", "60", "--record", "all", "--quiet"],
    }
    # Two shards of one tiny campaign, the second made with other episodes per cell.
    (root / "shards").mkdir()
    tiny_campaign(root / "shards")
    campaign = str(root / "shards" / "c.yaml")
    made["shard0of2"] = ["eval", campaign, "--shard", "0/2", "--episodes-per-cell", "2", "--quiet"]
    made["shard1of2x"] = ["eval", campaign, "--shard", "1/2", "--episodes-per-cell", "4", "--quiet"]
    templates = {}
    for name, args in made.items():
        path = root / f"{name}.db"
        r = subprocess.run([ecosim] + args + ["--out", str(path)], capture_output=True, text=True,
                           timeout=120)
        if r.returncode != 0:
            raise RuntimeError(f"making {name}.db failed ({r.returncode}): {r.stderr.strip()}")
        templates[name] = (path, db_state(path))
    steps = open_ro(templates["rec60"][0]).execute("SELECT steps FROM episodes").fetchone()[0]
    if steps != 60:
        raise RuntimeError(f"rec60.db: episode 0 has {steps} steps, not 60")
    return templates


# ---- one case -----------------------------------------------------------------------------------

def expand(text, mapping):
    for key, value in mapping.items():
        text = text.replace("{" + key + "}", str(value))
    return text


def prepare(case, d, templates):
    """Copies the case's databases, runs its setup; returns placeholders and the states before."""
    mapping = {"scn": SCENARIO, "dir": d}
    before = {}
    for key, template in case.get("dbs", {}).items():
        path = d / (key + ".db")
        path.parent.mkdir(parents=True, exist_ok=True)
        if template != "own":
            shutil.copyfile(templates[template][0], path)
            before[key] = templates[template][1]
        mapping[key] = path
    if case.get("setup"):
        case["setup"](d)
    for key, template in case.get("dbs", {}).items():
        if template == "own":
            before[key] = db_state(mapping[key])
    return mapping, before


def run_binary(ecosim, argv, unprivileged):
    kwargs = {}
    if unprivileged and os.geteuid() == 0:
        kwargs = dict(user=NOBODY, group=NOBODY, extra_groups=[])
    try:
        return subprocess.run([ecosim] + argv, capture_output=True, text=True, timeout=60,
                              cwd="/", **kwargs)
    except subprocess.TimeoutExpired as e:
        return subprocess.CompletedProcess(argv, "timeout", e.stdout or "", e.stderr or "")


def restore_permissions(d):
    for dirpath, dirnames, filenames in os.walk(d):
        os.chmod(dirpath, 0o755)
        for f in filenames:
            path = os.path.join(dirpath, f)
            # Only regular files: a symlink (a loop) or a FIFO is left as it is.
            if stat.S_ISREG(os.lstat(path).st_mode):
                os.chmod(path, 0o644)


def by_code(value, code):
    """A field that may depend on the exit code (a dict code -> value)."""
    return value.get(code) if isinstance(value, dict) else value


def check_db(name, path, before, mode, journal, runs_same):
    """Problems with one database after the case, as text."""
    problems = []
    if not path.exists():
        return [f"{name}: deleted"]
    if mode == "bytes" and sha256(path) != before["sha"]:
        problems.append(f"{path.name}: bytes changed")
    after = db_state(path)
    if before["counts"] is not None:
        if after["integrity"] != "ok":
            problems.append(f"{path.name}: integrity_check {after['integrity'] or after.get('error')}")
        if mode in ("bytes", "rows") and after["counts"] != before["counts"]:
            diff = [f"{t} {before['counts'].get(t)} -> {n}" for t, n in (after["counts"] or {}).items()
                    if before["counts"].get(t) != n]
            problems.append(f"{path.name}: rows changed ({', '.join(diff) or 'tables differ'})")
    if journal and after["journal"] != journal:
        problems.append(f"{path.name}: journal_mode {after['journal']}, expected {journal}")
    if runs_same and (after["counts"] or {}).get("runs") != before["counts"].get("runs"):
        problems.append(f"runs: {before['counts'].get('runs')} -> {(after['counts'] or {}).get('runs')} rows")
    return problems


def check_case(case, result, mapping, before):
    """The list of problems; empty when the case passed."""
    problems = []
    codes = case["code"] if isinstance(case["code"], tuple) else (case["code"],)
    if result.returncode not in codes:
        problems.append(f"exit {result.returncode}, expected {'/'.join(map(str, codes))}")
    fragments = by_code(case.get("err"), result.returncode) or ()
    fragments = [expand(f, mapping) for f in ((fragments,) if isinstance(fragments, str) else fragments)]
    if fragments and not any(f in result.stderr for f in fragments):
        problems.append("stderr lacks " + " or ".join(repr(f) for f in fragments))
    mode = by_code(case.get("unchanged", "bytes"), result.returncode) or "bytes"
    for key in case.get("dbs", {}):
        problems += check_db(key, mapping[key], before[key], mode, case.get("journal"),
                             case.get("runs_same"))
    for p in case.get("absent", []):
        if pathlib.Path(expand(p, mapping)).exists():
            problems.append(f"{expand(p, mapping)} was created")
    return problems


def first_line(text):
    lines = [l for l in text.splitlines() if l.strip()]
    return lines[0].strip() if lines else "(no stderr)"


def run_case(case, ecosim, root, templates):
    d = root / case["name"]
    d.mkdir()
    os.chmod(d, 0o755)
    mapping, before = prepare(case, d, templates)
    argv = [expand(a, mapping) for a in case["argv"]]
    result = run_binary(ecosim, argv, case.get("unprivileged", False))
    restore_permissions(d)
    return result, check_case(case, result, mapping, before)


# ---- the suite ----------------------------------------------------------------------------------

def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--ecosim", default=str(REPO / "build" / "release" / "ecosim"))
    p.add_argument("--only", action="append", help="run only this case (repeatable)")
    p.add_argument("--keep", action="store_true", help="keep the temporary directory")
    return p.parse_args()


def selected(only):
    names = {c["name"] for c in CASES}
    for n in only or []:
        if n not in names:
            print(f"bad_inputs: no case named {n!r} (cases: {', '.join(sorted(names))})",
                  file=sys.stderr)
            sys.exit(2)
    return [c for c in CASES if not only or c["name"] in only]


def report(case, result, problems):
    """True if the case went as the table says. A `known` row (a defect still open, named there)
    is expected to fail: it is shown as KNOWN, and a pass is a failure until the row is updated."""
    status = "PASS" if not problems else "FAIL"
    if case.get("known"):
        status = "KNOWN" if problems else "FAIL"
        problems = [f"open defect: {case['known']}"] + problems if problems else [
            f"passes now: remove known= ({case['known']})"]
        ok = status == "KNOWN"
        print(f"{status}  {case['name']}  exit {result.returncode}  {first_line(result.stderr)}")
        for p in problems:
            print(f"      {p}")
        return ok
    tag = f" [issue {issue_of(case)} item {case[f'issue{issue_of(case)}']}]" if issue_of(case) else ""
    print(f"{status}  {case['name']}{tag}  exit {result.returncode}  {first_line(result.stderr)}")
    for p in problems:
        print(f"      {p}")
    return not problems


def issue_of(case):
    """12, 19 or 33 for a row of the defects that issue lists (field issue12 / 19 / 33), else None."""
    return next((n for n in ISSUES if case.get(f"issue{n}")), None)


ISSUES = (12, 19, 33)


def main():
    args = parse_args()
    cases = selected(args.only)
    root = pathlib.Path(tempfile.mkdtemp(prefix="ecosim-bad-inputs-"))
    os.chmod(root, 0o755)
    start = time.monotonic()
    try:
        # A private copy of the binary: a rebuild during the suite does not change it.
        ecosim = str(root / "ecosim")
        shutil.copy2(args.ecosim, ecosim)
        try:
            templates = make_templates(ecosim, root)
        except (RuntimeError, subprocess.TimeoutExpired) as e:
            print(f"bad_inputs: setup failed: {e}", file=sys.stderr)
            return 2
        results = {}
        for section, issue in (("existing behaviour", None),
                               ("issue 12 (the defects it lists, by item)", 12),
                               ("issue 19 (the defects it lists, by item)", 19),
                               ("issue 33 (the defects it lists, by item)", 33)):
            part = [c for c in cases if issue_of(c) == issue]
            if part:
                print(f"-- {section}")
            for case in part:
                results[case["name"]] = report(case, *run_case(case, ecosim, root, templates))
        passed = sum(results.values())
        counts = []
        for number in ISSUES:
            rows = [c["name"] for c in cases if issue_of(c) == number]
            counts.append(f"issue {number} rows: {sum(results[n] for n in rows)} of {len(rows)} passed")
        print(f"{len(results)} cases, {passed} passed ({'; '.join(counts)}; "
              f"{time.monotonic() - start:.1f} s)")
        return 0 if passed == len(results) else 1
    finally:
        if args.keep:
            print(f"kept {root}")
        else:
            restore_permissions(root)
            shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
