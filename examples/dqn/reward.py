#!/usr/bin/python3
"""The training objective of a DQN model (train.py), measured as tools/policy-reward.sh measures
the shipped policies: the average reward per step over the episodes of `ecosim run --config
TRAINING_FILE --seed 7`, from the run_rewards view, with its delta-method 95 % interval.

    /usr/bin/python3 examples/dqn/reward.py examples/dqn/dqn.pt --episodes 100 --out results/dqn-reward.db
    tools/policy-reward.sh policies/av_with_e.train.yaml 100 policies/av_with_e.policy   # the same for AV w/ e
"""
import argparse
import hashlib
import os
import sqlite3
import sys

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import torch  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import dqn  # noqa: E402
import ecosim  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("model")
    ap.add_argument("--config", default=os.path.join(ROOT, "policies/av_with_e.train.yaml"))
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--seed", type=int, default=7, help="as tools/policy-reward.sh (default 7)")
    ap.add_argument("--out", required=True, help="results database for the episodes")
    a = ap.parse_args(argv)
    torch.set_num_threads(1)
    try:
        net, meta = dqn.load(a.model)
    except (OSError, ValueError) as e:
        print(f"reward.py: {e}", file=sys.stderr)
        return 2
    with open(a.model, "rb") as f:
        driver = "dqn-" + hashlib.sha256(f.read()).hexdigest()[:12]
    with ecosim.Env(ecosim.SCENARIO, config=a.config, observation="continuous", seed=a.seed,
                    settings={"record.steps": "none"}, record=a.out, driver=driver) as env:
        for k in range(a.episodes):
            obs, info = env.reset(options={"episode": k}) if k else env.reset(seed=a.seed)
            while True:
                action = dqn.greedy(net, dqn.scale(obs, meta["horizon_m"]), info["action_mask"])
                obs, _, terminated, truncated, info = env.step(action)
                if terminated or truncated:
                    break
    con = sqlite3.connect(f"file:{a.out}?mode=ro", uri=True)
    row = con.execute("SELECT episodes, reward_per_step, reward_per_step_half, collision_rate_pct, "
                      "collision_rate_lo_pct, collision_rate_hi_pct, lane_changes, mean_speed_mps "
                      "FROM run_rewards WHERE policy = ?", ("python:" + driver,)).fetchone()
    n, r, h, c, lo, hi, lc, v = row
    interval = "" if h is None else f" [{r - h:.2f}, {r + h:.2f}]"  # none for one episode
    print(f"{driver}: {n} episodes, reward per step {r:.2f}{interval}, "
          f"collisions {c:.1f} % [{lo:.1f}, {hi:.1f}], {lc:.2f} lane changes, {v:.2f} m/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
