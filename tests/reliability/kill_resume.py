#!/usr/bin/python3
"""kill -9 of the real ecosim binary at random points, then the same command again: the resumed
result must equal that of an uninterrupted run.

Three command kinds, each first run once uninterrupted (the reference):
  run-w1  `ecosim run` of the shipped scenario, 60 episodes of 20 steps, every step recorded,
          --workers 1;
  run-w2  the same with --workers 2; the kill hits in turn the whole process group, the parent
          only (its workers outlive it) or one worker;
  train   `ecosim train` of a tiny copy of policies/level1.train.yaml in the temporary directory
          (absolute scenario and vehicle paths, 200 episodes of 20 steps, cars [2, 3],
          block_episodes 2, checkpoint_episodes 2; the policy and the learning curves in the
          temporary directory, never in policies/).
Each trial starts from nothing, kills the command with SIGKILL after a random delay (seeded by
--seed, so reproducible), sometimes kills the rerun too, then reruns it to completion. After every
kill: `pragma integrity_check` of the database, no episode stored without all its step rows, the
learning-curve blocks contiguous. After the rerun: every table equal to the reference's (the
tables of tests/mpi/compare_results.py, plus all other tables without ids, timestamps and command
lines; the commands use the same paths, so configuration texts compare too) and, for train, a
byte-identical policy file.

    /usr/bin/python3 tests/reliability/kill_resume.py [--ecosim PATH] [--kills N] [--seed S]
                                                      [--kinds run-w1,run-w2,train] [--keep]

--kills N is per command kind (default 3). One line per kill; a summary with the counts. Exit 1
if a check failed, 2 if a reference run failed.
"""
import argparse
import os
import pathlib
import random
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests" / "mpi"))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import compare_results  # noqa: E402  (tests/mpi/compare_results.py: the run tables, compared)

SCENARIO = REPO / "sumo_scenarios" / "highway3" / "scenario.sumocfg"
TRAIN_SOURCE = REPO / "policies" / "level1.train.yaml"
RUN_EPISODES, TRAIN_EPISODES, STEPS = 60, 200, 20
IGNORED_COLUMNS = {"run_id", "campaign_id", "started_at", "finished_at", "command_line"}


# ---- the commands -------------------------------------------------------------------------------

def run_job(workers):
    def argv(work):
        return ["run", str(SCENARIO), "--episodes", str(RUN_EPISODES), "--episode-steps",
                str(STEPS), "--record", "all", "--workers", str(workers), "--out",
                str(work / "results.db"), "--quiet"]
    targets = ["group", "parent", "worker"] if workers > 1 else ["parent"]
    return dict(argv=argv, db="results.db", policy=None, targets=targets, total=RUN_EPISODES)


def train_yaml(work):
    """policies/level1.train.yaml, made tiny and pointed at `work`."""
    edits = {
        "scenario": str(SCENARIO),
        "vehicle": str(REPO / "data" / "vehicles" / "leaf40" / "vehicle.yaml"),
        "episodes": str(TRAIN_EPISODES), "episode_steps": str(STEPS), "cars": "[2, 3]",
        "out": str(work / "curves.db"), "policy": str(work / "level1.policy"),
        "block_episodes": "2", "checkpoint_episodes": "2",
    }
    lines = []
    for line in TRAIN_SOURCE.read_text().splitlines():
        m = re.match(r"^(\s*)(\w+):(\s*)([^#]*?)(\s*#.*)?$", line)
        if m and m.group(2) in edits and m.group(4):
            line = f"{m.group(1)}{m.group(2)}: {edits.pop(m.group(2))}"
        lines.append(line)
    if edits:
        raise RuntimeError(f"{TRAIN_SOURCE}: keys not found: {', '.join(edits)}")
    path = work / "train.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


def train_job():
    def argv(work):
        return ["train", str(work / "train.yaml"), "--quiet"]
    return dict(argv=argv, db="curves.db", policy="level1.policy", targets=["parent"],
                total=TRAIN_EPISODES, setup=train_yaml)


JOBS = {"run-w1": lambda: run_job(1), "run-w2": lambda: run_job(2), "train": train_job}


# ---- processes ----------------------------------------------------------------------------------

def start(ecosim, argv, log):
    return subprocess.Popen([ecosim] + argv, stdout=subprocess.DEVNULL, stderr=log,
                            start_new_session=True)


def group_members(pgid):
    """Living (not zombie) processes of a process group."""
    pids = []
    for entry in pathlib.Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z" and int(fields[2]) == pgid:
            pids.append(int(entry.name))
    return pids


def deliver(proc, target):
    """SIGKILL to the target; returns what was killed."""
    if target == "group":
        os.killpg(proc.pid, signal.SIGKILL)
        return "group"
    if target == "worker":
        deadline = time.monotonic() + 1.0  # the parent may not have forked its workers yet
        while proc.poll() is None and time.monotonic() < deadline:
            workers = [p for p in group_members(proc.pid) if p != proc.pid]
            if workers:
                os.kill(workers[0], signal.SIGKILL)
                return "worker"
            time.sleep(0.005)
        if proc.poll() is not None:
            return "nothing (the command finished while a worker was looked for)"
        os.kill(proc.pid, signal.SIGKILL)
        return "parent (no worker alive)"
    os.kill(proc.pid, signal.SIGKILL)
    return "parent"


def wait_group(proc, timeout=60.0):
    """Waits for the command and every process of its group; returns how many outlived the kill
    and whether they had to be killed after `timeout`."""
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        pass
    left = len(group_members(proc.pid))
    deadline = time.monotonic() + timeout
    while group_members(proc.pid) and time.monotonic() < deadline:
        time.sleep(0.01)
    forced = bool(group_members(proc.pid))
    if forced:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    return left, forced


# ---- databases ----------------------------------------------------------------------------------

def query(con, sql):
    return con.execute(sql).fetchone()[0]


def has_table(con, name):
    return query(con, f"SELECT count(*) FROM sqlite_master WHERE name = '{name}'") == 1


def after_kill_state(db):
    """(problems, stored): the checks after a kill, and how much is stored."""
    if not db.exists():
        return [], 0
    try:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
        integrity = query(con, "PRAGMA integrity_check")
        problems = [] if integrity == "ok" else [f"integrity_check: {integrity}"]
        stored = 0
        if has_table(con, "episodes"):
            stored = query(con, "SELECT count(*) FROM episodes")
            partial = query(con, "SELECT count(*) FROM episodes e WHERE steps_recorded = 1 AND "
                                 "steps != (SELECT count(*) FROM ego_steps s WHERE "
                                 "s.run_id = e.run_id AND s.episode = e.episode)")
            stray = query(con, "SELECT count(*) FROM ego_steps s WHERE NOT EXISTS (SELECT 1 FROM "
                               "episodes e WHERE e.run_id = s.run_id AND e.episode = s.episode)")
            if partial or stray:
                problems.append(f"{partial} episodes without all their steps, {stray} stray steps")
        if has_table(con, "training_blocks"):
            n, top = con.execute("SELECT count(*), max(block) FROM training_blocks").fetchone()
            if n and top != n - 1:
                problems.append(f"training_blocks not contiguous: {n} rows, last block {top}")
            stored = max(stored, query(con, "SELECT coalesce(max(episodes_end), 0) "
                                            "FROM training_blocks"))
        con.close()
        return problems, stored
    except sqlite3.DatabaseError as e:
        return [f"cannot read {db.name}: {e}"], 0


def other_tables(db):
    """Every table compare_results does not compare, without ids, timestamps and command lines."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    out = {}
    names = [r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
    for t in names:
        if t in compare_results.TABLES:
            continue
        cols = [r[1] for r in con.execute(f'PRAGMA table_info("{t}")')
                if r[1] not in IGNORED_COLUMNS and "host" not in r[1] and not r[1].endswith("pid")]
        rows = con.execute(f'SELECT {", ".join(cols)} FROM "{t}"').fetchall() if cols else []
        out[f"{t} (all columns)"] = sorted(rows, key=repr)
    con.close()
    return out


def tables(db):
    out = compare_results.dump(db)
    out.update(other_tables(db))
    return out


def differences(job, work, ref):
    """How the resumed outputs differ from the reference's (empty when they are the same)."""
    a, b = tables(ref / job["db"]), tables(work / job["db"])
    diff = [f"{t} ({len(a[t])} vs {len(b.get(t, []))} rows)" for t in a if a[t] != b.get(t)]
    diff += [f"{t} (only in the resumed run)" for t in b if t not in a]
    if job["policy"]:
        p = work / job["policy"]
        if not p.exists():
            diff.append("no policy file")
        elif p.read_bytes() != (ref / job["policy"]).read_bytes():
            diff.append("policy file differs")
    return diff


# ---- trials -------------------------------------------------------------------------------------

def clean(work):
    for p in work.iterdir():
        if p.name not in ("train.yaml", "log"):
            p.unlink()


def reference(ecosim, job, work, ref):
    """The uninterrupted run: its duration; its outputs moved to `ref`."""
    clean(work)
    t0 = time.monotonic()
    r = subprocess.run([ecosim] + job["argv"](work), capture_output=True, text=True, timeout=300)
    elapsed = time.monotonic() - t0
    if r.returncode != 0:
        raise RuntimeError(f"reference run failed ({r.returncode}): {r.stderr.strip()}")
    for name in filter(None, (job["db"], job["policy"])):
        shutil.move(work / name, ref / name)
    return elapsed


def kill_once(ecosim, job, work, delay, target):
    """Starts the command, kills it after `delay` s; returns a dict describing the kill."""
    with open(work / "log", "ab") as log:
        proc = start(ecosim, job["argv"](work), log)
        time.sleep(delay)
        running = proc.poll() is None
        what = deliver(proc, target) if running else "nothing"
        left, forced = wait_group(proc)
    problems, stored = after_kill_state(work / job["db"])
    return dict(running=running, what=what, left=left, forced=forced, problems=problems,
                stored=stored, code=proc.returncode)


def describe(kind, number, delay, k):
    """The first part of a kill's line."""
    if not k["running"]:
        state = f"the command had finished (exit {k['code']}) before the kill"
    else:
        state = f"killed {k['what']}"
        if k["what"] == "worker":
            state += f" (the command exited {k['code']})"
        if k["left"]:
            state += f", {k['left']} process(es) outlived it" + (" (killed after 60 s)" if k["forced"] else "")
    checks = "; ".join(k["problems"]) or "integrity ok"
    return f"kill {number} {kind}: at {delay:.2f} s: {state}; {k['stored']} episodes stored, {checks}"


def trial(ecosim, kind, job, work, ref, ref_time, rng, kills, counters):
    """Kills the command `kills` times in a row (each rerun killed again), then completes it."""
    clean(work)
    lines, ok = [], True
    left_share = 1.0
    for i in range(kills):
        target = job["targets"][counters["n"][kind] % len(job["targets"])]
        # A worker lives only while episodes remain: aim at the first 70 % of the run.
        late = 0.7 if target == "worker" else 0.95
        delay = rng.uniform(0.02, late) * ref_time * max(left_share, 0.1)
        counters["n"][kind] += 1
        k = kill_once(ecosim, job, work, delay, target)
        counters["delivered" if k["running"] else "late"] += 1
        counters["integrity failures"] += bool(k["problems"])
        ok &= not k["problems"]
        left_share = 1.0 - k["stored"] / job["total"]
        lines.append(describe(kind, counters["n"][kind], delay, k))
    t0 = time.monotonic()
    r = subprocess.run([ecosim] + job["argv"](work), capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        result = f"rerun exit {r.returncode}: {r.stderr.strip().splitlines()[-1:]}"
        counters["resume failures"] += 1
        ok = False
    else:
        diff = differences(job, work, ref)
        counters["resumes identical" if not diff else "resumes differing"] += 1
        ok &= not diff
        result = (f"rerun exit 0 in {time.monotonic() - t0:.2f} s, "
                  + ("identical to the uninterrupted run" if not diff else "DIFFERS: " + ", ".join(diff)))
    for line in lines[:-1]:
        print(f"{'PASS' if ok else 'FAIL'}  {line}; rerun killed again (next line)")
    print(f"{'PASS' if ok else 'FAIL'}  {lines[-1]}; {result}")
    return ok


def run_kind(ecosim, kind, root, kills, rng, counters):
    job = JOBS[kind]()
    work, ref = root / kind / "work", root / kind / "ref"
    work.mkdir(parents=True)
    ref.mkdir()
    if job.get("setup"):
        job["setup"](work)
    ref_time = reference(ecosim, job, work, ref)
    print(f"-- {kind}: ecosim {' '.join(job['argv'](work))}  (uninterrupted: {ref_time:.2f} s)")
    ok = True
    while kills > 0:
        chain = min(kills, rng.choice((1, 1, 2)))
        ok &= trial(ecosim, kind, job, work, ref, ref_time, rng, chain, counters)
        kills -= chain
    return ok


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--ecosim", default=str(REPO / "build" / "release" / "ecosim"))
    p.add_argument("--kills", type=int, default=3, help="kills per command kind (default 3)")
    p.add_argument("--seed", type=int, default=1, help="seed of the kill times (default 1)")
    p.add_argument("--kinds", default=",".join(JOBS), help="command kinds (default: all)")
    p.add_argument("--keep", action="store_true", help="keep the temporary directory")
    return p.parse_args()


def main():
    args = parse_args()
    kinds = args.kinds.split(",")
    for k in kinds:
        if k not in JOBS:
            sys.exit(f"kill_resume: unknown kind {k!r} (kinds: {', '.join(JOBS)})")
    rng = random.Random(args.seed)
    root = pathlib.Path(tempfile.mkdtemp(prefix="ecosim-kill-resume-"))
    counters = {"n": {k: 0 for k in kinds}, "delivered": 0, "late": 0, "integrity failures": 0,
                "resume failures": 0, "resumes identical": 0, "resumes differing": 0}
    start_time = time.monotonic()
    try:
        ecosim = str(root / "ecosim")  # a private copy: a rebuild during the test changes nothing
        shutil.copy2(args.ecosim, ecosim)
        ok = True
        for kind in kinds:
            ok &= run_kind(ecosim, kind, root, args.kills, rng, counters)
    except (RuntimeError, subprocess.TimeoutExpired) as e:
        print(f"kill_resume: {e}", file=sys.stderr)
        return 2
    finally:
        if args.keep:
            print(f"kept {root}")
        else:
            shutil.rmtree(root, ignore_errors=True)
    total = sum(counters["n"].values())
    print(f"{total} kills (seed {args.seed}; " + ", ".join(f"{k} {n}" for k, n in counters["n"].items())
          + f"): {counters['delivered']} while running, {counters['late']} after the command had "
          f"finished; integrity failures {counters['integrity failures']}; reruns: "
          f"{counters['resumes identical']} identical, {counters['resumes differing']} differing, "
          f"{counters['resume failures']} failed; {time.monotonic() - start_time:.1f} s")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
