"""The files the package ships, found from the package itself (share/, a copy of the source
tree's files in its layout, so that the experiment file's relative paths hold): the three-lane
ring with its experiment file, the four policies it names, and the vehicles and drive cycles."""
import os

from . import _ecosim

SHARE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "share")
# The shipped three-lane ring (sumo_scenarios/highway3) and the experiment file beside it.
SCENARIO = os.path.join(SHARE, "sumo_scenarios", "highway3", "scenario.sumocfg")
# AV w/ e, AV w/o e and the level-1 and level-2 policies (policies/*.policy).
POLICIES = os.path.join(SHARE, "policies")
# The vehicles and drive cycles (data/): what a configuration without ego.vehicle uses, unless
# $ECOSIM_DATA_DIR names another directory.
DATA_DIR = os.path.join(SHARE, "data")

_ecosim.set_data_dir(DATA_DIR)
