"""The statistics of the results views, for tools that summarise episodes themselves.

The formulas live once, in the SQL of ecosim's views (src/results/sql_intervals.cpp); these
functions evaluate that same SQL, so a table made in Python gives the views' numbers.
"""
import contextlib
import functools
import sqlite3

from ._ecosim import _rate_sql


@functools.lru_cache(maxsize=1)
def _rate_query():
    z_table, estimate, lo, hi = _rate_sql("k", "n")
    return (f"WITH {z_table}, r AS (SELECT ?1 AS k, ?2 AS n) "
            f"SELECT {estimate}, {lo}, {hi} FROM r, z")


def wilson(k, n):
    """A rate of k in n, in %, with its 95 % Wilson score interval: (estimate, lo, hi), as the
    views' collision_rate_pct, _lo_pct and _hi_pct (NaN for n = 0)."""
    if n == 0:
        return (float("nan"),) * 3
    with contextlib.closing(sqlite3.connect(":memory:")) as con:
        return tuple(float(v) for v in con.execute(_rate_query(), (int(k), int(n))).fetchone())
