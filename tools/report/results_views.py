"""What the tools read from a results database, in one place: the views and tables of
docs/results-schema.md (cell_metrics of a campaign, run_rewards of a run, the learning curves of a
training run) and the runs that read a given input file (run_files). The scripts format; they do
not name tables or recompute what a view gives.

    from report import results_views   # a script in tools/ (tools/report is a package)
    import results_views               # a script in tools/report
It imports nothing of its own folder, so that both work.
"""
import os
import sqlite3
import urllib.parse


def open_read_only(db):
    """The database opened read-only, as ecosim's reading commands open it (SqliteDb::
    open_read_only): a finished WAL database in a directory it may not write (SQLite cannot make
    the -shm file there) is opened as immutable, which is exact once no write-ahead log is left."""
    uri = "file:" + urllib.parse.quote(os.path.abspath(db))
    con = sqlite3.connect(uri + "?mode=ro", uri=True)
    try:
        con.execute("SELECT count(*) FROM sqlite_master").fetchone()
        return con
    except sqlite3.OperationalError:
        wal = db + "-wal"
        if os.path.exists(wal) and os.path.getsize(wal) > 0:
            raise
        con.close()
        return sqlite3.connect(uri + "?mode=ro&immutable=1", uri=True)


class ViewsError(Exception):
    """A database that is not the results database a tool expects."""


def connect(db):
    """The database read-only, rows as sqlite3.Row (by column name or position)."""
    if not os.path.exists(db):
        raise ViewsError(f"{db}: no such results database")
    try:
        con = open_read_only(db)
    except sqlite3.DatabaseError as e:
        raise ViewsError(f"{db}: expected an ecosim results database ({e})") from None
    con.row_factory = sqlite3.Row
    return con


def campaign_ids(con, name=None):
    """[(campaign_id, name)] of the stored campaigns (those named `name` if given), oldest first."""
    q = "SELECT campaign_id, name FROM campaigns"
    return [tuple(r) for r in con.execute(q + (" WHERE name = ?" if name else "") +
                                          " ORDER BY campaign_id", (name,) if name else ())]


def cell_metrics(con, campaign_id):
    """The cell_metrics rows of a campaign, in the campaign file's order."""
    return con.execute("SELECT * FROM cell_metrics WHERE campaign_id = ? ORDER BY position",
                       (campaign_id,)).fetchall()


def cell_totals(con, campaign_id, policy, environment):
    """Over all densities of (policy, environment): episodes, ego collisions, those w/ filter,
    add-on aborts, and the episode-weighted sums of lane changes and mean speed (None without
    episodes)."""
    return con.execute(
        "SELECT sum(episodes) AS episodes, sum(ego_collisions) AS ego_collisions, "
        "sum(ego_collisions_filtered) AS ego_collisions_filtered, "
        "sum(addon_aborts) AS addon_aborts, sum(lane_changes * episodes) AS lane_changes_sum, "
        "sum(mean_speed_mps * episodes) AS speed_sum FROM cell_metrics "
        "WHERE campaign_id = ? AND policy = ? AND environment = ?",
        (campaign_id, policy, environment)).fetchone()


def run_rewards(con, run_id=None):
    """The run_rewards rows (reward per step with its delta-method half width), by run id."""
    if not has(con, "run_rewards"):
        raise ViewsError("no run_rewards view (written before issue 21): rerun the same command "
                         "with this ecosim, which adds the view and no episodes")
    where = "" if run_id is None else " WHERE run_id = ?"
    return con.execute("SELECT * FROM run_rewards" + where + " ORDER BY run_id",
                       () if run_id is None else (run_id,)).fetchall()


def training_blocks(con, run_id=None):
    """The learning-curve rows of a run (of every run if None), by run and block. The columns of
    results schema 2 (visit_entropy, kept_visit_share) are None in older databases."""
    have = columns(con, "training_blocks")
    extra = [c if c in have else f"NULL AS {c}" for c in ("visit_entropy", "kept_visit_share")]
    where = "" if run_id is None else " WHERE run_id = ?"
    return con.execute(
        "SELECT run_id, block, episodes_end, steps_total, block_steps, mean_reward, "
        "average_reward, collision_rate, mean_lane_changes, mean_speed_mps, entropy, "
        f"states_visited, {', '.join(extra)} FROM training_blocks{where} ORDER BY run_id, block",
        () if run_id is None else (run_id,)).fetchall()


def training_run_ids(con):
    """The ids of the runs with learning-curve rows, oldest first."""
    return [r[0] for r in con.execute("SELECT DISTINCT run_id FROM training_blocks ORDER BY run_id")]


def last_training_block(con, run_id=None):
    """The last block of a run (of the first run with blocks if None), or None."""
    if run_id is None:
        ids = training_run_ids(con)
        if not ids:
            return None
        run_id = ids[0]
    rows = training_blocks(con, run_id)
    return rows[-1] if rows else None


def runs_with_file(con, role, name):
    """The ids of the runs (oldest first) whose input file of `role` in run_files (e.g.
    'training', 'experiment', 'policy:level1') is named `name` (its last path component)."""
    return [r[0] for r in con.execute(
        "SELECT run_id, path FROM run_files WHERE role = ? ORDER BY run_id", (role,))
        if os.path.basename(r[1]) == name]


def has(con, name):
    """Whether the database has a table or view of this name."""
    return con.execute("SELECT count(*) FROM sqlite_master WHERE name = ?", (name,)).fetchone()[0] > 0


def columns(con, table):
    return {r[1] for r in con.execute(f"PRAGMA table_info({table})")}
