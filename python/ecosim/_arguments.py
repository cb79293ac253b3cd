"""Python arguments checked at the boundary, with ecosim's messages (issue 33 F-K): a float, a
string or a bool is not a whole number, and every range is the command line's."""
import json
import math

import numpy as np

from ._ecosim import ACTIONS, InputError

MAX_SEED = 2 ** 53          # --seed's range
MAX_EPISODE = 2 ** 31 - 1   # episode indices are C++ ints

# The named options of `ecosim run` and the keys they set.
SHORT = {"cars": "traffic.cars", "ego_policy": "ego.policy"}


def setting(key, value):
    """KEY=VALUE as `--set` takes it: strings as written, everything else as JSON (YAML reads it)."""
    if isinstance(value, np.generic):  # numpy scalars (np.int64(5)) as the Python numbers they hold
        value = value.item()
    if isinstance(value, str):
        text = value
    elif isinstance(value, bool):
        text = "true" if value else "false"
    else:
        try:
            text = json.dumps(value, default=lambda v: v.tolist() if isinstance(v, np.ndarray) else str(v))
        except (TypeError, ValueError) as e:
            raise InputError(f"{key}: expected a number, a string, a list or a map, found {value!r} ({e})")
    return f"{key}={text}"


def whole(name, value, lo, hi):
    """`value` as an int in [lo, hi]: ints and numpy integers only (not bool, float or str)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise InputError(f"{name}: expected a whole number in [{lo}, {hi}], found {value!r}")
    v = int(value)
    if not lo <= v <= hi:
        raise InputError(f"{name}: expected a whole number in [{lo}, {hi}], found {v}")
    return v


def action(value, strict=True):
    """An action index. strict=False (Env.step) leaves a whole number within a C++ int to the
    core, whose message lists the actions; VecEnv checks all of it before any worker moves."""
    if not strict and isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_)):
        if -2 ** 31 <= int(value) < 2 ** 31:
            return int(value)
    return whole("action", value, 0, len(ACTIONS) - 1)


def probability(value):
    """NaN (not known) or a probability in [0, 1]."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"probability: expected a number in [0, 1] or nan, found {value!r}")
    p = float(value)
    if not (math.isnan(p) or 0.0 <= p <= 1.0):
        raise InputError(f"probability: expected a number in [0, 1] or nan, found {p!r}")
    return p
