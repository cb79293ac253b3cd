#!/usr/bin/env python3
"""The training objective of a DQN model (train.py), measured as tools/policy-reward.sh measures
the shipped policies: the average reward per step over episodes 0..N-1 of `ecosim run --config
TRAINING_FILE --seed 7`, sum(R) / sum(T) with the delta-method 95 % interval of the run_rewards
view, computed on this run's episodes (a rerun continues the run).

    python examples/dqn/reward.py examples/dqn/dqn.pt --episodes 100 --out results/dqn-reward.db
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
import dqn  # noqa: E402  (beside this script)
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
    if a.episodes < 1:
        ap.error(f"--episodes: expected a whole number >= 1, found {a.episodes}")
    with ecosim.Env(ecosim.SCENARIO, config=a.config, observation="continuous", seed=a.seed,
                    settings={"record.steps": "none"}, record=a.out, driver=driver) as env:
        run_id = env.run_id()
        stored = set(env.stored_episodes())  # a rerun continues the run
        for k in range(a.episodes):
            if k in stored:
                continue
            obs, info = env.reset(options={"episode": k})
            while True:
                action = dqn.greedy(net, dqn.scale(obs, meta["horizon_m"]), info["action_mask"])
                obs, _, terminated, truncated, info = env.step(action)
                if terminated or truncated:
                    break
    con = sqlite3.connect(f"file:{a.out}?mode=ro", uri=True)
    # This run's episodes only (0..episodes-1), as run_rewards computes them.
    row = con.execute(
        "WITH e AS (SELECT * FROM episodes WHERE run_id = ?1 AND episode < ?2), "
        "r AS (SELECT count(*) AS n, sum(steps) AS t, sum(reward_r) AS total, "
        "sum(collision_step IS NOT NULL) AS k, avg(ego_lane_changes) AS lc, avg(mean_speed_mps) AS v FROM e) "
        "SELECT r.n, r.total / r.t, CASE WHEN r.n > 1 THEN 1.959963984540054 * sqrt(sum((e.reward_r - "
        "r.total / r.t * e.steps) * (e.reward_r - r.total / r.t * e.steps)) / (r.n - 1) / (1.0 * r.t * r.t / r.n)) END, "
        "100.0 * r.k / r.n, r.k, r.lc, r.v FROM r, e", (run_id, a.episodes)).fetchone()
    n, r, h, c, k, lc, v = row
    _, lo, hi = ecosim.stats.wilson(k, n)  # the views' interval
    interval = "" if h is None else f" [{r - h:.2f}, {r + h:.2f}]"  # none for one episode
    print(f"{driver}: {n} episodes, reward per step {r:.2f}{interval}, "
          f"collisions {c:.1f} % [{lo:.1f}, {hi:.1f}], {lc:.2f} lane changes, {v:.2f} m/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
