"""A small DQN over ecosim's continuous observation (issue 22's example; README.md here).

Double DQN (van Hasselt et al. 2016) with a target network, a uniform replay buffer, Huber loss
and epsilon-greedy exploration, all restricted to the actions the environment allows now
(info["action_mask"]): the greedy action, the exploring draw and the bootstrap's max run over the
allowed actions only. What is ours to choose is in HYPERPARAMETERS, stored in every model file.
"""
import json
import math

import numpy as np
import torch

# [chosen] The usual DQN settings for a small control task (none tuned on the evaluation).
HYPERPARAMETERS = {
    "hidden": [128, 128],
    "gamma": 0.98,                 # a horizon of ~50 s of the 200-s episode
    "learning_rate": 5e-4,
    "batch": 128,
    "replay": 200_000,
    "learning_starts": 10_000,
    "train_every": 2,              # env steps per gradient step
    "target_every": 2_000,         # env steps between target-network copies
    "epsilon_start": 1.0,
    "epsilon_end": 0.05,
    "epsilon_fraction": 0.25,      # of the training's steps, linear decay
    "reward_scale": 0.01,          # R of the spec section 6 is -10^4 on a collision, O(1) otherwise
    "huber_delta": 1.0,
}

ACTIONS = 7
OBSERVATION = 13


def scale(obs, horizon_m):
    """The continuous observation to O(1): gaps / horizon, range rates / 10 m/s, lane / 2,
    speed / 30 m/s, SOC / 100 %."""
    x = np.asarray(obs, dtype=np.float32).copy()
    x[0:10:2] /= horizon_m
    x[1:10:2] /= 10.0
    x[10] /= 2.0
    x[11] /= 30.0
    x[12] /= 100.0
    return x


def q_network(hidden):
    layers, width = [], OBSERVATION
    for h in hidden:
        layers += [torch.nn.Linear(width, h), torch.nn.ReLU()]
        width = h
    layers.append(torch.nn.Linear(width, ACTIONS))
    return torch.nn.Sequential(*layers)


def masked_argmax(q, mask):
    """The best allowed action of each row (mask: bool, True = allowed)."""
    return torch.where(mask, q, torch.full_like(q, -math.inf)).argmax(dim=-1)


class Replay:
    """A ring of the last `size` transitions (observation, action, reward, next observation, the
    next state's mask, terminated)."""

    def __init__(self, size, rng):
        self.obs = np.zeros((size, OBSERVATION), np.float32)
        self.next = np.zeros((size, OBSERVATION), np.float32)
        self.action = np.zeros(size, np.int64)
        self.reward = np.zeros(size, np.float32)
        self.next_mask = np.zeros((size, ACTIONS), bool)
        self.done = np.zeros(size, np.float32)
        self.size, self.n, self.at, self.rng = size, 0, 0, rng

    def add(self, obs, action, reward, next_obs, next_mask, done):
        i = self.at
        self.obs[i], self.action[i], self.reward[i] = obs, action, reward
        self.next[i], self.next_mask[i], self.done[i] = next_obs, next_mask, done
        self.at, self.n = (i + 1) % self.size, min(self.n + 1, self.size)

    def sample(self, batch):
        j = self.rng.integers(0, self.n, batch)
        return (torch.from_numpy(self.obs[j]), torch.from_numpy(self.action[j]),
                torch.from_numpy(self.reward[j]), torch.from_numpy(self.next[j]),
                torch.from_numpy(self.next_mask[j]), torch.from_numpy(self.done[j]))


class Agent:
    def __init__(self, hp, seed):
        torch.manual_seed(seed)
        self.hp = hp
        self.online = q_network(hp["hidden"])
        self.target = q_network(hp["hidden"])
        self.target.load_state_dict(self.online.state_dict())
        self.opt = torch.optim.Adam(self.online.parameters(), lr=hp["learning_rate"])
        self.rng = np.random.default_rng(seed)
        self.replay = Replay(hp["replay"], self.rng)

    def act(self, x, mask, epsilon):
        if self.rng.random() < epsilon:
            return int(self.rng.choice(np.flatnonzero(mask)))
        return greedy(self.online, x, mask)

    def learn(self):
        hp = self.hp
        obs, action, reward, nxt, nmask, done = self.replay.sample(hp["batch"])
        with torch.no_grad():  # Double DQN: the online net picks, the target net values
            best = masked_argmax(self.online(nxt), nmask)
            value = self.target(nxt).gather(1, best[:, None]).squeeze(1)
            target = reward + hp["gamma"] * (1.0 - done) * value
        q = self.online(obs).gather(1, action[:, None]).squeeze(1)
        loss = torch.nn.functional.huber_loss(q, target, delta=hp["huber_delta"])
        self.opt.zero_grad()
        loss.backward()
        self.opt.step()
        return float(loss)

    def sync(self):
        self.target.load_state_dict(self.online.state_dict())


def greedy(net, x, mask):
    with torch.no_grad():
        q = net(torch.from_numpy(x))
    return int(masked_argmax(q, torch.from_numpy(np.asarray(mask, bool))))


def save(path, net, meta):
    """The network's weights and how it was made (meta), in one torch file."""
    torch.save({"state_dict": net.state_dict(), "meta": meta}, path)


def load(path):
    """(network, meta) of a file save() wrote; a clear error for anything else."""
    try:
        blob = torch.load(path, map_location="cpu")
        meta = blob["meta"]
        net = q_network(meta["hyperparameters"]["hidden"])
        net.load_state_dict(blob["state_dict"])
    except FileNotFoundError:
        raise
    except Exception as e:  # a truncated or foreign file
        raise ValueError(f"{path}: not a DQN model of examples/dqn ({type(e).__name__}: {e})") from e
    net.eval()
    return net, meta


def describe(meta):
    return json.dumps(meta, indent=1, sort_keys=True)
