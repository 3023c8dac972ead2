"""Box: a box of R^n as Gymnasium's `spaces.Box` is, duck-typed, so that sizing a network or checking an
action needs nothing installed. Where `gymnasium` is importable, `box()` returns its own Box instead."""

import numpy as np


class Box:
    """Every array of `shape` and `dtype` with low <= x <= high elementwise (bounds may be infinite)."""

    def __init__(self, low, high, shape, dtype=np.float64, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """Uniform where both bounds are finite, normal (unit spread) where neither is."""
        bounded = np.isfinite(self.low) & np.isfinite(self.high)
        x = self._rng.standard_normal(self.shape)
        u = self._rng.uniform(np.where(bounded, self.low, 0), np.where(bounded, self.high, 1))
        return np.where(bounded, u, x).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype, "same_kind")
                and bool(np.all(x >= self.low) and np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


def box(low, high, shape, dtype=np.float64):
    """gymnasium.spaces.Box where Gymnasium is installed, else the Box above."""
    try:
        from gymnasium import spaces
    except ImportError:
        return Box(low, high, shape, dtype)
    return spaces.Box(low=low, high=high, shape=tuple(shape), dtype=dtype)
