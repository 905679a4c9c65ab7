"""Gymnasium's spaces where gymnasium is importable; otherwise stand-ins with the same
attributes (shape, dtype, low, high, n) and contains/sample/seed, so that the module never
needs gymnasium (CONTRACTS.md, "Python module")."""
import numpy as np

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym
    from gymnasium.spaces import Box, Discrete, MultiDiscrete

    GYMNASIUM = True
    Env = _gym.Env
except ImportError:
    _gym = None
    GYMNASIUM = False

    class Env:
        """The base of planbench's environments when gymnasium is not installed."""

        metadata = {"render_modes": []}
        render_mode = None
        spec = None

        def reset(self, *, seed=None, options=None):
            if seed is not None or not hasattr(self, "_np_random"):
                self._np_random = np.random.default_rng(seed)

        @property
        def np_random(self):
            if not hasattr(self, "_np_random"):
                self._np_random = np.random.default_rng()
            return self._np_random

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

    class Box:
        """gymnasium.spaces.Box's attributes and checks."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            if shape is None:
                shape = np.shape(low) if np.ndim(low) else np.shape(high)
            self.shape = tuple(shape)
            self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
            self._rng = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)
            return [seed]

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                    and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

        __contains__ = contains

        def sample(self):
            low = np.where(np.isfinite(self.low), self.low, -1.0)
            high = np.where(np.isfinite(self.high), self.high, 1.0)
            return self._rng.uniform(low, high).astype(self.dtype)

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    class Discrete:
        """gymnasium.spaces.Discrete's attributes and checks."""

        def __init__(self, n, seed=None, start=0):
            self.n = int(n)
            self.start = int(start)
            self.shape = ()
            self.dtype = np.dtype(np.int64)
            self._rng = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)
            return [seed]

        def contains(self, x):
            if isinstance(x, (int, np.integer)) or (isinstance(x, np.ndarray) and x.shape == ()
                                                    and np.issubdtype(x.dtype, np.integer)):
                return self.start <= int(x) < self.start + self.n
            return False

        __contains__ = contains

        def sample(self):
            return np.int64(self.start + self._rng.integers(self.n))

        def __repr__(self):
            return f"Discrete({self.n})"

    class MultiDiscrete:
        """gymnasium.spaces.MultiDiscrete's attributes (the vector form of Discrete)."""

        def __init__(self, nvec, seed=None):
            self.nvec = np.asarray(nvec, np.int64)
            self.shape = self.nvec.shape
            self.dtype = np.dtype(np.int64)
            self._rng = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)
            return [seed]

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.issubdtype(x.dtype, np.integer)
                    and bool(np.all(x >= 0)) and bool(np.all(x < self.nvec)))

        __contains__ = contains

        def sample(self):
            return self._rng.integers(self.nvec).astype(np.int64)


def autoreset_mode(same_step=False):
    """metadata["autoreset_mode"] of the vector environments: Gymnasium 1.x's NEXT_STEP (or
    SAME_STEP), its enum where gymnasium has it, else the enum's value."""
    if GYMNASIUM:
        try:
            from gymnasium.vector import AutoresetMode
            return AutoresetMode.SAME_STEP if same_step else AutoresetMode.NEXT_STEP
        except ImportError:  # gymnasium 0.x has no modes
            pass
    return "SameStep" if same_step else "NextStep"
