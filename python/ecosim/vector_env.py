"""n Envs, each in a process of its own (libsumo holds one simulation per process)."""
import multiprocessing

import numpy as np

from ._arguments import MAX_SEED, action, whole
from ._ecosim import ACTIONS, InputError
from .env import Env
from .spaces import discrete


def _worker(conn, index, n, args, kwargs):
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
        n = whole("n", n, 1, VecEnv.MAX_ENVS)
        ctx = multiprocessing.get_context("spawn")
        self._conns, self._procs = [], []
        for i in range(n):
            parent, child = ctx.Pipe()
            p = ctx.Process(target=_worker, args=(child, i, n, (scenario,), kwargs), daemon=True)
            p.start()
            self._conns.append(parent)
            self._procs.append(p)
        self.num_envs = n
        self.action_space = discrete(len(ACTIONS))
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
            seed = whole("seed", seed, 0, MAX_SEED)
        for c in self._conns:
            c.send(("reset", seed))
        out = self._gather()
        return np.stack([o for o, _ in out]), [i for _, i in out]

    def step(self, actions):
        if len(actions) != self.num_envs:
            raise InputError(f"actions: expected {self.num_envs}, found {len(actions)}")
        checked = [action(a) for a in actions]  # Env.step's rule, before any worker moves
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
