"""Box spaces: gymnasium.spaces.Box when Gymnasium is importable, else a
built-in Box with the same interface (low, high, shape, dtype, sample,
contains, seed, np_random)."""
from __future__ import annotations

import numpy as np

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym

    HAVE_GYMNASIUM = True
except ImportError:  # the default on machines without PyPI
    _gym = None
    HAVE_GYMNASIUM = False


class _BuiltinBox:
    """A float box [low, high] of a fixed shape, like gymnasium.spaces.Box."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low)
        self.shape = tuple(int(s) for s in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self, mask=None):
        x = self.np_random.uniform(self.low, self.high, size=self.shape)
        return x.astype(self.dtype)

    def contains(self, x) -> bool:
        if not isinstance(x, np.ndarray):  # as Gymnasium: a list or scalar in the box's dtype
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return (
            x.shape == self.shape
            and np.can_cast(x.dtype, self.dtype)
            and bool(np.all(np.isfinite(x)))
            and bool(np.all(x >= self.low))
            and bool(np.all(x <= self.high))
        )

    def __contains__(self, x) -> bool:
        return self.contains(x)

    def __eq__(self, other) -> bool:
        return (
            isinstance(other, _BuiltinBox)
            and self.shape == other.shape
            and self.dtype == other.dtype
            and np.array_equal(self.low, other.low)
            and np.array_equal(self.high, other.high)
        )

    def __repr__(self) -> str:
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


Box = _gym.spaces.Box if HAVE_GYMNASIUM else _BuiltinBox
