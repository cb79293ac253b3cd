"""Policies by name or file, and the FSM, acting for an Env's ego."""
from ._ecosim import _Policy


class Policy:
    """A policy by name (level0, random, constant:<action>) or file, or the FSM (fsm), acting for
    an Env's ego: `choose(env)` for env.step (not the FSM), or env.step_with(policy)."""

    def __init__(self, spec):
        self._core = _Policy(str(spec))

    @property
    def observation_count(self):
        return self._core.observation_count()

    def choose(self, env):
        """(action, probability, source) for env's ego now, drawn from the episode's stream; the
        FSM refuses (it commands speeds, not actions: env.step_with(policy))."""
        return self._core.choose(env._core)
