"""What the report reads from a results database: the campaign, its cells' metrics (the
cell_metrics view), the missing cells, paired per-episode data for the findings, and provenance."""
import os
import re
import sqlite3

from results_views import open_read_only


class ReportError(Exception):
    """Bad input: the report exits 2 with this message."""


def connect(db):
    if not os.path.exists(db):
        raise ReportError(f"{db}: no such results database")
    try:
        con = open_read_only(db)
        con.execute("SELECT count(*) FROM sqlite_master").fetchone()
    except sqlite3.DatabaseError as e:
        raise ReportError(f"{db}: not an SQLite results database ({e})")
    tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master")}
    if "cell_metrics" not in tables:
        raise ReportError(f"{db}: no campaigns (results schema 4, written by `ecosim eval`); "
                          "found tables: " + ", ".join(sorted(tables)))
    return con


def campaign(con, db, name=None):
    rows = con.execute("SELECT campaign_id, name, file, file_text, command_line, episodes_per_cell, "
                       "started_at, finished_at FROM campaigns ORDER BY campaign_id").fetchall()
    if name is not None:
        rows = [r for r in rows if r[1] == name]
    if not rows:
        raise ReportError(f"{db}: no campaign" + (f" named '{name}'" if name else "") +
                          " (run `ecosim eval CAMPAIGN.yaml` first)")
    keys = ["id", "name", "file", "file_text", "command_line", "episodes_per_cell", "started_at",
            "finished_at"]
    return dict(zip(keys, rows[-1]))  # the newest


METRIC_COLUMNS = [
    "policy", "environment", "cars", "episodes_planned", "episodes", "ego_collisions",
    "ego_collisions_filtered", "collision_rate_pct", "collision_rate_lo_pct",
    "collision_rate_hi_pct", "collision_rate_filtered_pct", "collision_rate_filtered_lo_pct",
    "collision_rate_filtered_hi_pct", "lane_changes", "lane_changes_half", "mpge", "mpge_half",
    "mpge_clean", "mpge_clean_half", "mean_speed_mps", "mean_speed_half"]


# Results schema 5 (issue 18): energy beside the mean of per-episode MPGe; schema 6 (issue 20):
# the safety add-on's aborts; schema 8 (issue 30): the traction limit's cuts and the energy
# balance's violations. None from older databases.
ENERGY_COLUMNS = ["mpge_undefined_episodes", "mpge_total", "mpge_ke_corrected", "addon_aborts",
                  "limit_cut_steps", "cars_limit_cut_steps", "balance_violations"]


def cell_metrics(con, campaign_id):
    """{(policy, environment, cars): row dict} of the cells with stored episodes."""
    out = {}
    have = {r[1] for r in con.execute("PRAGMA table_info(cell_metrics)")}
    cols = METRIC_COLUMNS + [c if c in have else f"NULL AS {c}" for c in ENERGY_COLUMNS]
    names = METRIC_COLUMNS + ENERGY_COLUMNS
    for r in con.execute("SELECT " + ", ".join(cols) +
                         " FROM cell_metrics WHERE campaign_id = ? ORDER BY position",
                         (campaign_id,)):
        d = dict(zip(names, r))
        out[(d["policy"], d["environment"], d["cars"])] = d
    return out


def cells(con, campaign_id):
    """Every cell of the campaign in order, with its run id and episodes planned and stored."""
    return [dict(zip(["policy", "environment", "cars", "run_id", "planned", "stored"], r))
            for r in con.execute(
                "SELECT c.policy, c.environment, c.cars, c.run_id, c.episodes, "
                "(SELECT count(*) FROM episodes e WHERE e.run_id = c.run_id "
                " AND e.episode < c.episodes) FROM campaign_cells c WHERE c.campaign_id = ? "
                "ORDER BY c.position", (campaign_id,))]


def paired_episodes(con, campaign_id, environment, policies):
    """{(cars, episode): {policy: (hit, mpge, lane_changes, speed)}} for the given policies in one
    environment: episode k of every cell at the same n_c had the same draws (common random
    numbers), so these tuples pair up."""
    out = {}
    q = ("SELECT policy, cars, episode, hit, mpge, lane_changes, speed FROM cell_episodes "
         "WHERE campaign_id = ? AND environment = ? AND policy IN (%s)" %
         ",".join("?" * len(policies)))
    for p, cars, k, hit, mpge, lc, v in con.execute(q, (campaign_id, environment, *policies)):
        out.setdefault((cars, k), {})[p] = (hit, mpge, lc, v)
    return out


def final_lanes(con, campaign_id, policy, environment, cars):
    """The ego's lane at the end of each episode of a cell (0 = right-most), or None when the
    campaign stored no per-step rows."""
    rows = con.execute(
        "SELECT v.lane FROM campaign_cells c JOIN vehicle_steps v ON v.run_id = c.run_id "
        "AND v.vehicle = 0 AND v.episode < c.episodes "
        "JOIN episodes e ON e.run_id = v.run_id AND e.episode = v.episode AND v.step = e.steps "
        "WHERE c.campaign_id = ? AND c.policy = ? AND c.environment = ? AND c.cars = ?",
        (campaign_id, policy, environment, cars)).fetchall()
    return [r[0] for r in rows] if rows else None


def provenance(con, campaign_id):
    """Versions and inputs of the campaign's runs: each distinct value with how many cells."""
    runs = con.execute(
        "SELECT r.run_id, r.ecosim_version, r.git_revision, r.sumo_version FROM runs r "
        "JOIN campaign_cells c ON c.run_id = r.run_id WHERE c.campaign_id = ?",
        (campaign_id,)).fetchall()
    versions = {}
    for _, ev, git, sumo in runs:
        key = (ev, git, sumo)
        versions[key] = versions.get(key, 0) + 1
    files = {}
    for role, path, content in con.execute(
            "SELECT DISTINCT f.role, f.path, f.content FROM run_files f JOIN campaign_cells c "
            "ON c.run_id = f.run_id WHERE c.campaign_id = ? ORDER BY f.role, f.path",
            (campaign_id,)):
        if role.startswith("policy:") or role.startswith("scenario") or role == "experiment" \
                or role == "vehicle":
            first = content.splitlines()[0] if content else ""
            checksum = first if role.startswith("policy:") else crc_of(content)
            files[(role.split(":")[0] if role.startswith("policy:") else role, path)] = checksum
    return versions, files


def crc_of(text):
    import zlib
    return "crc32 %08x, %d bytes" % (zlib.crc32(text.encode()) & 0xFFFFFFFF, len(text.encode()))


def training_curves(dbs, required=False):
    """{name: [(episodes_end, average_reward, mean_reward)]} of the newest training run of each
    policy name in the training-curves databases `dbs` (a later database wins for a name in two),
    or {} if there is none. `required` (--training given): a missing file or one that is not an
    ecosim results database is a ReportError (issue 19: a traceback, or silently nothing)."""
    curves = {}
    for db in dbs:
        curves.update(_training_curves_of(db, required))
    return curves


def _training_curves_of(db, required):
    if not db or not os.path.exists(db):
        if required:
            raise ReportError(f"{db}: --training: no such file")
        return {}
    try:
        con = open_read_only(db)
        runs = {}
        for run_id, text in con.execute(
                "SELECT run_id, config_text FROM runs WHERE kind = 'train' ORDER BY run_id"):
            m = re.search(r"^training:\n  name: (\S+)", text, re.M)
            if m:
                runs[m.group(1)] = run_id
        return {name: con.execute("SELECT episodes_end, average_reward, mean_reward FROM "
                                  "training_blocks WHERE run_id = ? ORDER BY block",
                                  (run_id,)).fetchall()
                for name, run_id in runs.items()}
    except sqlite3.DatabaseError as e:
        raise ReportError(f"{db}: --training: expected a training-curves database (ecosim "
                          f"results), found a file SQLite cannot read as one ({e})") from None
