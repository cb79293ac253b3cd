"""ecosim.stats evaluates the views' own SQL of Wilson's interval."""
import math

import ecosim


def test_wilson_matches_the_textbook_interval():
    # 3 of 10 at 95 %: Wilson's score interval is [10.78, 60.32] % (Newcombe 1998, method 3).
    est, lo, hi = ecosim.stats.wilson(3, 10)
    assert est == 30.0
    assert math.isclose(lo, 10.779, abs_tol=5e-3)
    assert math.isclose(hi, 60.322, abs_tol=5e-3)


def test_wilson_is_exact_at_the_ends_and_undefined_without_trials():
    assert ecosim.stats.wilson(0, 50)[1] == 0.0
    assert ecosim.stats.wilson(50, 50)[2] == 100.0
    assert all(math.isnan(v) for v in ecosim.stats.wilson(0, 0))
