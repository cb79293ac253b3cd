#!/usr/bin/env python3
"""Trains the DQN of dqn.py on ecosim.Env in AV w/ e's training world (README.md here).

    python examples/dqn/train.py --steps 4000000 --seed 1 --out examples/dqn/dqn.pt

The world is the training file's (default policies/av_with_e.train.yaml: the 15/55/30 mix,
n_c uniform in 21..30, reward R1 + R2 with w5 = 5, SOC at the start uniform in [15, 90] %);
episodes 0, 1, 2, ... of --seed follow each other. Prints a progress line every --log-every
steps (also written to OUT's .log.csv) and saves the model every --save-every steps and at the end;
Ctrl-C saves what there is. One thread: the same arguments give the same model.
"""
import argparse
import csv
import os
import subprocess
import sys
import time
from collections import deque

# Before numpy and torch load OpenBLAS: one thread, so that the same arguments give the same model.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import torch  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
import dqn  # noqa: E402  (beside this script)
import ecosim  # noqa: E402


def git_commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=4_000_000, help="environment steps (default 4e6)")
    ap.add_argument("--seed", type=int, default=1, help="episodes' seed and the network's")
    ap.add_argument("--out", default=os.path.join(HERE, "dqn.pt"), help="model file to write")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "sumo_scenarios/highway3/scenario.sumocfg"))
    ap.add_argument("--config", default=os.path.join(ROOT, "policies/av_with_e.train.yaml"),
                    help="experiment or training file of the world (default AV w/ e's training)")
    ap.add_argument("--log-every", type=int, default=50_000)
    ap.add_argument("--save-every", type=int, default=500_000)
    ap.add_argument("--hp", action="append", default=[], metavar="KEY=VALUE",
                    help="replace a hyperparameter of dqn.py (stored in the model file)")
    a = ap.parse_args(argv)
    for name in ("steps", "log_every", "save_every"):
        if getattr(a, name) < 1:
            ap.error(f"--{name.replace('_', '-')}: expected a whole number >= 1, found {getattr(a, name)}")
    hp = dict(dqn.HYPERPARAMETERS)
    for item in a.hp:
        key, sep, value = item.partition("=")
        if not sep or key not in hp:
            ap.error(f"--hp {item}: expected KEY=VALUE with KEY one of {', '.join(hp)}")
        try:
            hp[key] = type(hp[key])(value) if not isinstance(hp[key], list) else [int(v) for v in value.split(",")]
        except ValueError:
            ap.error(f"--hp {item}: expected a {type(hp[key]).__name__} for {key}, found {value!r}")

    torch.set_num_threads(1)
    agent = dqn.Agent(hp, a.seed)
    env = ecosim.Env(a.scenario, config=a.config, observation="continuous")
    horizon = env.horizon_m
    meta = {
        "made_by": "examples/dqn/train.py " + " ".join(argv if argv is not None else sys.argv[1:]),
        "steps": 0, "seed": a.seed, "config": os.path.relpath(a.config, ROOT),
        "scenario": os.path.relpath(a.scenario, ROOT), "commit": git_commit(),
        "horizon_m": horizon, "hyperparameters": hp, "torch": torch.__version__,
    }
    log_path = os.path.splitext(a.out)[0] + ".log.csv"
    log = open(log_path, "w", newline="")
    writer = csv.writer(log)
    writer.writerow(["steps", "episodes", "epsilon", "reward_per_step_last100",
                     "collision_rate_last100", "loss", "steps_per_s"])

    obs, info = env.reset(seed=a.seed)
    x = dqn.scale(obs, horizon)
    returns, hits = deque(maxlen=100), deque(maxlen=100)
    ep_reward, ep_steps, episodes, loss = 0.0, 0, 0, float("nan")
    decay = max(1, int(hp["epsilon_fraction"] * a.steps))
    t0 = time.time()

    def save():
        meta["steps"] = step
        meta["episodes"] = episodes
        dqn.save(a.out, agent.online, meta)

    step = 0
    try:
        while step < a.steps:
            eps = hp["epsilon_end"] + (hp["epsilon_start"] - hp["epsilon_end"]) * max(0.0, 1 - step / decay)
            action = agent.act(x, info["action_mask"], eps)
            obs, r, terminated, truncated, info = env.step(action)
            x2 = dqn.scale(obs, horizon)
            # A truncated episode (its last step) still bootstraps; a collision ends it.
            agent.replay.add(x, action, r * hp["reward_scale"], x2, info["action_mask"], float(terminated))
            ep_reward += r
            ep_steps += 1
            step += 1
            x = x2
            if terminated or truncated:
                returns.append(ep_reward / ep_steps)
                hits.append(float(terminated))
                episodes += 1
                ep_reward, ep_steps = 0.0, 0
                obs, info = env.reset()
                x = dqn.scale(obs, horizon)
            if step >= hp["learning_starts"] and step % hp["train_every"] == 0:
                loss = agent.learn()
            if step % hp["target_every"] == 0:
                agent.sync()
            if step % a.log_every == 0 or step == a.steps:
                rate = step / (time.time() - t0)
                row = [step, episodes, round(eps, 4),
                       round(float(np.mean(returns)), 4) if returns else "",
                       round(float(np.mean(hits)), 4) if hits else "", round(loss, 5), round(rate)]
                writer.writerow(row)
                log.flush()
                print(f"step {step:>9,}/{a.steps:,}  episodes {episodes:>6}  eps {eps:.3f}  "
                      f"R/step (last 100) {row[3]}  collisions (last 100) {row[4]}  "
                      f"{rate:,.0f} steps/s  eta {(a.steps - step) / rate / 60:.0f} min", flush=True)
            if step % a.save_every == 0:
                save()
    except KeyboardInterrupt:
        print(f"interrupted at step {step}: saving what there is", file=sys.stderr)
    save()
    env.close()
    log.close()
    print(f"wrote {a.out} ({step} steps, {episodes} episodes) and {log_path}")


if __name__ == "__main__":
    main()
