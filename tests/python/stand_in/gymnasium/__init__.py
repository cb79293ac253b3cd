"""A stand-in for the `gymnasium` package, which Debian 12 does not have: just what ecosim's
package uses of it (Env, spaces.Discrete and Box, register and make), so that a test can check
that ecosim subclasses gymnasium.Env, uses its spaces and registers its id when it is importable.
It does not check ecosim against the real gymnasium; docs/python.md says so."""
import numpy as np

from . import spaces

registry = {}


class Env:
    np_random = None

    def reset(self, *, seed=None, options=None):
        if seed is not None or self.np_random is None:
            self.np_random = np.random.default_rng(seed)


class _Spec:
    def __init__(self, id, entry_point, kwargs):
        self.id, self.entry_point, self.kwargs = id, entry_point, kwargs or {}


def register(id, entry_point, kwargs=None):
    if id in registry:
        raise ValueError(f"{id} registered twice")
    registry[id] = _Spec(id, entry_point, kwargs)


def make(id, **kwargs):
    spec = registry[id]
    module, name = spec.entry_point.split(":")
    cls = getattr(__import__(module), name)
    return cls(**{**spec.kwargs, **kwargs})
