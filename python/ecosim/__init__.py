"""ecosim from Python: the ego of the co-simulation as an agent (issue 22).

    import ecosim
    env = ecosim.Env(ecosim.SCENARIO, cars=25, seed=7)
    policy = ecosim.Policy(ecosim.POLICIES + "/av_with_e.policy")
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

The modules: env (Env), vector_env (VecEnv), policy (Policy), spaces (Discrete, Box), campaign
(Campaign, cell_seed), stats (the views' intervals) and shipped (the files the package ships: SCENARIO, POLICIES, DATA_DIR).
"""
from ._ecosim import ACTIONS, InputError
from ._version import __version__
from .campaign import Campaign, Cell, cell_seed
from .env import Env
from .policy import Policy
from .shipped import DATA_DIR, POLICIES, SCENARIO
from .spaces import Box, Discrete, gym
from . import stats
from .vector_env import VecEnv

__all__ = ["ACTIONS", "Env", "VecEnv", "Policy", "InputError", "Discrete", "Box", "cell_seed",
           "Campaign", "Cell", "SCENARIO", "POLICIES", "DATA_DIR", "GYM_ID", "stats"]

GYM_ID = "ecosim/Highway3-v0"

if gym:
    gym.register(id=GYM_ID, entry_point="ecosim:Env", kwargs={"scenario": SCENARIO})
