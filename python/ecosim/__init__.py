"""ecosim from Python: the ego of the co-simulation as an agent (issue 22).

    import ecosim
    env = ecosim.Env("sumo_scenarios/highway3/scenario.sumocfg", cars=25, seed=7)
    policy = ecosim.Policy("policies/av_with_e.policy")
    obs, info = env.reset()
    while True:
        action, probability, source = policy.choose(env)
        obs, reward, terminated, truncated, info = env.step(action, probability, source)
        if terminated or truncated:
            break

The world, traffic, powertrain and reward are `ecosim run`'s, read from the same experiment file
(the one beside the scenario, or `config`) with keyword settings as `ecosim run --set` takes them
(`cars=25` is `traffic.cars`; any key as `traffic__cars=25` or `settings={"traffic.cars": 25}`).
Episode k after `reset(seed=S)` is episode k of `ecosim run --seed S`; a policy that draws its
action with `Policy.choose(env)` draws from the episode's own stream, as the ego of `ecosim run`
does, so the episodes are the same step for step. Gymnasium's conventions are followed without
requiring the package; when `gymnasium` is importable, Env is a gymnasium.Env with gymnasium's
spaces, registered as "ecosim/Highway3-v0" (the shipped scenario and its experiment file).
libsumo holds one simulation per process: one Env at a time.
"""
import json
import math
import multiprocessing
import os

import numpy as np

from ._build import SOURCE_DIR
from ._ecosim import ACTIONS, InputError, _Env, _Policy
from ._ecosim import cell_seed as _cell_seed

try:  # optional (not a Debian 12 package): with it, Env is a gymnasium.Env with its spaces
    import gymnasium as _gym
except ImportError:
    _gym = None

__all__ = ["ACTIONS", "Env", "VecEnv", "Policy", "InputError", "Discrete", "Box", "cell_seed",
           "SCENARIO", "GYM_ID"]

# The shipped three-lane ring of the source tree this package was built from.
SCENARIO = os.path.join(SOURCE_DIR, "sumo_scenarios", "highway3", "scenario.sumocfg")
GYM_ID = "ecosim/Highway3-v0"

# The named options of `ecosim run` and the keys they set.
_SHORT = {"cars": "traffic.cars", "ego_policy": "ego.policy"}


class Discrete:
    """The actions 0 .. n-1 (gymnasium.spaces.Discrete's attributes)."""

    def __init__(self, n):
        self.n, self.shape, self.dtype = n, (), np.int64

    def sample(self, mask=None, rng=None):
        rng = rng or np.random.default_rng()
        allowed = [a for a in range(self.n) if mask is None or mask[a]]
        return int(rng.choice(allowed))

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n


class Box:
    """Values in [low, high] of a shape and dtype (gymnasium.spaces.Box's attributes)."""

    def __init__(self, low, high, shape, dtype):
        self.low = np.full(shape, low, dtype=dtype)
        self.high = np.full(shape, high, dtype=dtype)
        self.shape, self.dtype = shape, dtype

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))


def _discrete(n):
    return _gym.spaces.Discrete(n) if _gym else Discrete(n)


def _box(low, high, shape, dtype):
    return _gym.spaces.Box(low, high, shape, dtype) if _gym else Box(low, high, shape, dtype)


def _setting(key, value):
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


# Python arguments are checked here, at the boundary, with ecosim's messages (issue 33 F-K): a
# float, a string or a bool is not a whole number, and every range is the CLI's.
_MAX_SEED = 2 ** 53          # --seed's range
_MAX_EPISODE = 2 ** 31 - 1   # episode indices are C++ ints


def _whole(name, value, lo, hi):
    """`value` as an int in [lo, hi]: ints and numpy integers only (not bool, float or str)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise InputError(f"{name}: expected a whole number in [{lo}, {hi}], found {value!r}")
    v = int(value)
    if not lo <= v <= hi:
        raise InputError(f"{name}: expected a whole number in [{lo}, {hi}], found {v}")
    return v


def cell_seed(campaign_seed, cars):
    """The seed of the cell at n_c = `cars` of a campaign with seed `campaign_seed` (`ecosim
    eval`'s), for Env(..., vehicle_streams=True): its episode k is the cell's episode k."""
    return _cell_seed(_whole("campaign_seed", campaign_seed, 0, _MAX_SEED),
                      _whole("cars", cars, 0, 200))


def _action(value, strict=True):
    """An action index. strict=False (Env.step) leaves a whole number within a C++ int to the
    core, whose message lists the actions; VecEnv checks all of it before any worker moves."""
    if not strict and isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_)):
        if -2 ** 31 <= int(value) < 2 ** 31:
            return int(value)
    return _whole("action", value, 0, len(ACTIONS) - 1)


def _probability(value):
    """NaN (not known) or a probability in [0, 1]."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"probability: expected a number in [0, 1] or nan, found {value!r}")
    p = float(value)
    if not (math.isnan(p) or 0.0 <= p <= 1.0):
        raise InputError(f"probability: expected a number in [0, 1] or nan, found {p!r}")
    return p


class Env(_gym.Env if _gym else object):
    """The ego's environment: `ecosim run`'s episodes, one decision per step.

    record="results.db": every episode that ends goes to that results database, as a run of kind
    `python` named after `driver` (stored the moment it ends, as `ecosim run` stores each), so that
    `ecosim episodes` and `ecosim replay` read it; the seed is then the configuration's.
    observation="paper": the paper's discrete observation (13 values in 0..2 for the AV, or 11
    with observations=11), its index in info["observation_index"]; "continuous": float32 gaps (m)
    and range rates (m/s) of the five neighbours, lane, speed (m/s), SOC (%).
    vehicle_streams=True: every vehicle draws its decisions from a stream of its own, as the cells
    of `ecosim eval` do; with seed=ecosim.cell_seed(campaign_seed, n_c) and the campaign's
    settings, episode k is episode k of the campaign's cells at n_c (common random numbers).
    The default gives `ecosim run`'s episodes.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario, config=None, observation="paper", observations=13,
                 settings=None, record=None, driver="python", vehicle_streams=False, **overrides):
        if observation not in ("paper", "continuous"):
            raise ValueError(f"observation: expected 'paper' or 'continuous', found {observation!r}")
        sets = []
        for key, value in (settings or {}).items():
            sets.append(_setting(key, value))
        for key, value in overrides.items():
            sets.append(_setting(_SHORT.get(key, key.replace("__", ".")), value))
        self._core = _Env(str(scenario), "" if config is None else str(config), sets, observations,
                          "" if record is None else str(record), str(driver),
                          bool(vehicle_streams))
        self._mode = observation
        self._seed = self._core.seed()
        # The observation horizon (observation.horizon_m): a continuous gap of no neighbour.
        self.horizon_m = self._core.horizon_m()
        self.episode_steps = self._core.episode_steps()
        self._episode = -1
        self.action_space = _discrete(len(ACTIONS))
        if observation == "paper":
            self.observation_space = _box(0, 2, (observations,), np.int64)
        else:
            self.observation_space = _box(-np.inf, np.inf, (13,), np.float32)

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
        if _gym:  # seeds gymnasium's np_random, which wrappers may use; the episode is ecosim's
            super().reset(seed=seed)
        if seed is not None:
            self._seed, self._episode = _whole("seed", seed, 0, _MAX_SEED), -1
        episode = _whole("options['episode']", (options or {}).get("episode", self._episode + 1),
                         0, _MAX_EPISODE)
        self._core.reset(episode, self._seed)
        self._episode = episode
        return self._obs(), self._info()

    def step(self, action, probability=math.nan, source=0):
        """Carries out `action` (maintain if it is not allowed now; info["carried_out"] says)."""
        action = _action(action, strict=False)
        probability = _probability(probability)
        source = _whole("source", source, 0, 2)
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


def _vec_worker(conn, index, n, args, kwargs):
    """One Env in a process of its own: episodes index, index + n, index + 2n, ... of the seed."""
    try:
        env = Env(*args, **kwargs)
    except Exception as e:  # the parent re-raises it with the worker's message
        conn.send(e)
        conn.close()
        return
    conn.send(None)  # ready
    episode = index - n
    try:
        while True:
            cmd, arg = conn.recv()
            try:  # a refused command is answered with its error; the worker stays (issue 33 G)
                if cmd == "reset":
                    if arg is not None:
                        env._seed = int(arg)
                        episode = index - n
                    conn.send(env.reset(options={"episode": episode + n}))
                    episode += n
                elif cmd == "step":
                    obs, reward, terminated, truncated, info = env.step(arg)
                    if terminated or truncated:  # the next episode of this worker starts at once
                        info["final_observation"] = obs
                        episode += n
                        obs, _ = env.reset(options={"episode": episode})
                    conn.send((obs, reward, terminated, truncated, info))
                else:
                    break
            except Exception as e:
                conn.send(e)
    finally:
        env.close()
        conn.close()


class VecEnv:
    """n Envs, each in a process of its own (libsumo holds one simulation per process).

    Worker i plays episodes i, i + n, i + 2n, ... of the seed, so together the workers play the
    episodes of `ecosim run --seed S`. A worker whose episode ends starts its next one at once
    (info["final_observation"] holds the last observation), as Gymnasium's vector environments do.
    """

    # One process each: more than the machine has cores only queues them, and each holds a SUMO.
    MAX_ENVS = 256

    def __init__(self, n, scenario, **kwargs):
        n = _whole("n", n, 1, VecEnv.MAX_ENVS)
        ctx = multiprocessing.get_context("spawn")
        self._conns, self._procs = [], []
        for i in range(n):
            parent, child = ctx.Pipe()
            p = ctx.Process(target=_vec_worker, args=(child, i, n, (scenario,), kwargs), daemon=True)
            p.start()
            self._conns.append(parent)
            self._procs.append(p)
        self.num_envs = n
        self.action_space = _discrete(len(ACTIONS))
        try:
            self._gather()  # every worker made its Env, or the first error is raised here
        except BaseException:
            self.close()
            raise

    def _gather(self):
        out = []
        for i, c in enumerate(self._conns):
            try:
                out.append(c.recv())
            except (EOFError, OSError) as e:
                raise InputError(f"VecEnv: worker {i} ended without an answer ({e!r}); "
                                 "its Env cannot go on, close this VecEnv") from e
        for x in out:
            if isinstance(x, Exception):
                raise x
        return out

    def reset(self, seed=None):
        if seed is not None:
            seed = _whole("seed", seed, 0, _MAX_SEED)
        for c in self._conns:
            c.send(("reset", seed))
        out = self._gather()
        return np.stack([o for o, _ in out]), [i for _, i in out]

    def step(self, actions):
        if len(actions) != self.num_envs:
            raise InputError(f"actions: expected {self.num_envs}, found {len(actions)}")
        checked = [_action(a) for a in actions]  # Env.step's rule, before any worker moves
        for c, a in zip(self._conns, checked):
            c.send(("step", a))
        out = self._gather()
        obs, rewards, terminated, truncated, infos = zip(*out)
        return (np.stack(obs), np.asarray(rewards), np.asarray(terminated), np.asarray(truncated),
                list(infos))

    def close(self):
        for c in self._conns:
            try:
                c.send(("close", None))
            except (BrokenPipeError, OSError):
                pass
        for p in self._procs:
            p.join(timeout=10)
        self._conns, self._procs = [], []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


if _gym:
    _gym.register(id=GYM_ID, entry_point="ecosim:Env", kwargs={"scenario": SCENARIO})
