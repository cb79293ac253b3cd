"""The ego's environment: `ecosim run`'s episodes, one decision per step (Gymnasium's conventions)."""
import math

import numpy as np

from ._arguments import MAX_EPISODE, MAX_SEED, SHORT, setting, whole
from ._arguments import action as checked_action
from ._arguments import probability as checked_probability
from ._ecosim import ACTIONS, InputError, _Env
from .policy import Policy
from .spaces import box, discrete, gym


class Env(gym.Env if gym else object):
    """The ego's environment: `ecosim run`'s episodes, one decision per step.

    record="results.db": every episode that ends goes to that results database, as a run of kind
    `python` named after `driver` (stored the moment it ends, as `ecosim run` stores each), so that
    `ecosim episodes` and `ecosim replay` read it; the seed is then the configuration's.
    observation="paper": the paper's discrete observation (13 values in 0..2 for the AV, or 11
    with observations=11), its index in info["observation_index"]; "continuous": float32 gaps (m)
    and range rates (m/s) of the five neighbours, lane, speed (m/s), SOC (%).
    vehicle_streams=True: every vehicle draws its decisions from a stream of its own, as the cells
    of `ecosim eval` do; with seed=ecosim.cell_seed(campaign_seed, n_c) and the campaign's
    settings, episode k is episode k of the campaign's cells at n_c (common random numbers;
    ecosim.Campaign(file).env(n_c) makes that Env). The default gives `ecosim run`'s episodes.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario, config=None, observation="paper", observations=13,
                 settings=None, record=None, driver="python", vehicle_streams=False, **overrides):
        if observation not in ("paper", "continuous"):
            raise ValueError(f"observation: expected 'paper' or 'continuous', found {observation!r}")
        sets = []
        for key, value in (settings or {}).items():
            sets.append(setting(key, value))
        for key, value in overrides.items():
            sets.append(setting(SHORT.get(key, key.replace("__", ".")), value))
        self._core = _Env(str(scenario), "" if config is None else str(config), sets, observations,
                          "" if record is None else str(record), str(driver),
                          bool(vehicle_streams))
        self._mode = observation
        self._seed = self._core.seed()
        # The observation horizon (observation.horizon_m): a continuous gap of no neighbour.
        self.horizon_m = self._core.horizon_m()
        self.episode_steps = self._core.episode_steps()
        self._episode = -1
        self.action_space = discrete(len(ACTIONS))
        if observation == "paper":
            self.observation_space = box(0, 2, (observations,), np.int64)
        else:
            self.observation_space = box(-np.inf, np.inf, (13,), np.float32)

    def _obs(self):
        if self._mode == "paper":
            return np.asarray(self._core.observation(), dtype=np.int64)
        return self._core.continuous()

    def _info(self, reward=None, carried_out=None):
        info = self._core.progress()
        info["action_mask"] = np.asarray(self._core.action_mask(), dtype=bool)
        info["observation_index"] = self._core.observation_index()
        if reward is not None:
            info["reward_components"] = reward
            info["carried_out"] = carried_out
        return info

    def reset(self, seed=None, options=None):
        """Starts the next episode (episode 0 of `seed` if given; options={"episode": k} picks k)."""
        if gym:  # seeds gymnasium's np_random, which wrappers may use; the episode is ecosim's
            super().reset(seed=seed)
        if seed is not None:
            self._seed, self._episode = whole("seed", seed, 0, MAX_SEED), -1
        episode = whole("options['episode']", (options or {}).get("episode", self._episode + 1),
                         0, MAX_EPISODE)
        self._core.reset(episode, self._seed)
        self._episode = episode
        return self._obs(), self._info()

    def step(self, action, probability=math.nan, source=0):
        """Carries out `action` (maintain if it is not allowed now; info["carried_out"] says)."""
        action = checked_action(action, strict=False)
        probability = checked_probability(probability)
        source = whole("source", source, 0, 2)
        reward, carried_out, terminated, truncated = self._core.step(action, probability, source)
        return self._obs(), reward["r"], terminated, truncated, self._info(reward, carried_out)

    def step_with(self, policy):
        """One step driven by `policy` (an ecosim.Policy) inside the loop, as it drives the ego of
        `ecosim run --ego-policy`: the same episodes; for the FSM, which commands speeds of its
        own rather than one of the seven actions, the only way to drive. Returns what step does
        (info["carried_out"]: the action taken, for the FSM the nearest of the seven)."""
        if not isinstance(policy, Policy):
            raise InputError(f"step_with: expected an ecosim.Policy, found {type(policy).__name__}")
        reward, carried_out, terminated, truncated = self._core.step_with(policy._core)
        return self._obs(), reward["r"], terminated, truncated, self._info(reward, carried_out)

    def stored_episodes(self):
        """With record=: the episodes of this run (configuration and driver) stored already, in
        the database or by this Env; reset to one of them is refused. Empty without record."""
        return self._core.stored()

    def run_id(self):
        """With record=: the run's row in the database's runs table (0 without record)."""
        return self._core.run_id()

    def ego_steps(self):
        """The episode's steps as `ecosim run` stores them in ego_steps: (step, action, speed_mps,
        soc_pct, energy_j, distance_m, reward_r), then the observation index and probability."""
        return self._core.ego_steps()

    def close(self):
        self._core.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
