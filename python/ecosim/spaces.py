"""The action and observation spaces: gymnasium's when it is importable (it is not a Debian 12
package), else two small classes with the attributes of gymnasium.spaces.Discrete and Box."""
import numpy as np

try:
    import gymnasium as gym
except ImportError:
    gym = None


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


def discrete(n):
    return gym.spaces.Discrete(n) if gym else Discrete(n)


def box(low, high, shape, dtype):
    return gym.spaces.Box(low, high, shape, dtype) if gym else Box(low, high, shape, dtype)
