"""A campaign of `ecosim eval` from Python: its cells as `ecosim eval` plans them, and Envs that
play their episodes (common random numbers: episode k at n_c is episode k of every cell at n_c)."""
from dataclasses import dataclass

from ._arguments import MAX_SEED, whole
from ._ecosim import InputError, campaign_cells
from ._ecosim import cell_seed as _cell_seed
from .env import Env


def cell_seed(campaign_seed, cars):
    """The seed of the cell at n_c = `cars` of a campaign with seed `campaign_seed` (`ecosim
    eval`'s), for Env(..., vehicle_streams=True): its episode k is the cell's episode k."""
    return _cell_seed(whole("campaign_seed", campaign_seed, 0, MAX_SEED),
                      whole("cars", cars, 0, 200))


@dataclass(frozen=True)
class Cell:
    """One cell of a campaign, from its plan (absolute paths)."""
    policy: str            # the campaign's name of the ego's policy, e.g. av_with_e
    environment: str       # the campaign's name of the traffic, e.g. mix
    cars: int              # n_c
    ego_policy: str        # what ego.policy takes: a policy file, level0, fsm, ...
    seed: int              # cell_seed(campaign seed, cars)
    episodes: int
    episode_steps: int
    soc_start_pct: tuple   # (min, max) of the ego's SOC at the start, %
    mix: tuple             # level-0/1/2 shares of the cars
    level_policies: tuple  # the cars' policies by level
    scenario: str
    experiment: str        # the experiment file the cell's configuration starts from


class Campaign:
    """A campaign file of `ecosim eval`, read and planned by ecosim itself: a bad file raises
    ecosim.InputError with `ecosim eval`'s message. `out` replaces its record.out (one of the two
    must name a results database)."""

    def __init__(self, path, out=None):
        c = campaign_cells(str(path), "" if out is None else str(out))
        self.name, self.file, self.seed = c["name"], c["file"], c["seed"]
        self.episodes_per_cell, self.out = c["episodes_per_cell"], c["out"]
        self.cells = [Cell(**{**cell, "soc_start_pct": tuple(cell["soc_start_pct"]),
                              "mix": tuple(cell["mix"]),
                              "level_policies": tuple(cell["level_policies"])})
                      for cell in c["cells"]]

    @property
    def densities(self):
        """The campaign's n_c, in the order of its first cells."""
        return list(dict.fromkeys(cell.cars for cell in self.cells))

    def cell(self, cars, policy=None, environment=None):
        """The first cell at n_c = `cars` (of `policy` and `environment`, names of the campaign's,
        if given)."""
        for c in self.cells:
            if c.cars == cars and policy in (None, c.policy) and environment in (None, c.environment):
                return c
        raise InputError(f"{self.file}: no cell at n_c = {cars}"
                         + (f" of {policy}" if policy else "")
                         + (f" in {environment}" if environment else ""))

    def env(self, cars, environment=None, settings=None, **kwargs):
        """An Env whose episode k is episode k of the campaign's cells at n_c = `cars` in
        `environment` (default: the first cell's): the cell's experiment file, seed, episode
        length, SOC range and traffic, a stream per vehicle. The ego is driven from Python;
        keyword arguments go to Env (record=, driver=, observation=, ...)."""
        c = self.cell(cars, environment=environment)
        levels = ("level0", "level1", "level2")
        settings = {"episode_steps": c.episode_steps, "ego.soc_start_pct": list(c.soc_start_pct),
                    "traffic.mix": dict(zip(levels, c.mix)),
                    "traffic.policies": dict(zip(levels, c.level_policies)), **(settings or {})}
        return Env(c.scenario, config=c.experiment, cars=cars, vehicle_streams=True, seed=c.seed,
                   settings=settings, **kwargs)
