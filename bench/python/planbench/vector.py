"""planbench.make_vec: N environments stepped in C++ in one call with the GIL released, after
Gymnasium 1.x's vector API (gymnasium.vector.VectorEnv): batched NumPy arrays in and out,
next-step autoreset by default (metadata["autoreset_mode"]; autoreset_mode="same_step" for
Stable-Baselines3's convention), infos as a dict of arrays with "_key" masks. Environment i is
seeded with seed + i."""
import numpy as np

from . import _core
from .envs import as_scene
from .spaces import Box, Discrete, MultiDiscrete, autoreset_mode as _mode

_REASONS = np.array(["", "goal", "collision", "time_limit"], dtype=object)

try:  # pragma: no cover - depends on the machine
    from gymnasium.vector import VectorEnv as _Base
except ImportError:
    _Base = object


class VecEnv(_Base):
    """num_envs environments of one kind on one scene. step(actions) takes a num_envs x 2
    float array (drive) or num_envs integers (lattice) and returns (obs, rewards,
    terminations, truncations, infos). An environment whose episode ended on the last step is
    reset by the next one: its action is ignored and it returns its first observation, reward
    0, neither terminated nor truncated (Gymnasium's NEXT_STEP mode). With
    autoreset_mode="same_step" the ending step resets it instead: obs holds its first
    observation and infos["final_obs"] (rows masked by infos["_final_obs"]) the last one."""

    def __init__(self, kind, scene, num_envs, autoreset_mode="next_step", **params):
        self.scene = as_scene(scene)
        self.kind = kind
        self.num_envs = int(num_envs)
        if autoreset_mode not in ("next_step", "same_step"):
            raise ValueError("autoreset_mode expects one of: next_step, same_step")
        same = autoreset_mode == "same_step"
        self.metadata = {"autoreset_mode": _mode(same), "render_modes": []}
        self.render_mode = None
        self.spec = None
        if kind == "drive":
            self._core = _core.VecDriveCore(self.scene, dict(params), self.num_envs, same)
            one = _core.DriveCore(self.scene, dict(params))
            self.single_observation_space = Box(one.observation_low, one.observation_high,
                                                dtype=np.float32)
            self.single_action_space = Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
            self.action_space = Box(-1.0, 1.0, shape=(self.num_envs, 2), dtype=np.float32)
            low = np.tile(one.observation_low, (self.num_envs, 1))
            high = np.tile(one.observation_high, (self.num_envs, 1))
        elif kind == "lattice":
            self._core = _core.VecLatticeCore(self.scene, dict(params), self.num_envs, same)
            n = self._core.observation_size
            self.single_observation_space = Box(-1.0, 1.0, shape=(n,), dtype=np.float32)
            self.single_action_space = Discrete(self._core.num_actions)
            self.action_space = MultiDiscrete(np.full(self.num_envs, self._core.num_actions))
            low = np.full((self.num_envs, n), -1.0, np.float32)
            high = np.full((self.num_envs, n), 1.0, np.float32)
        else:
            raise ValueError(f"unknown environment '{kind}' (valid: drive, lattice)")
        self.observation_space = Box(low, high, dtype=np.float32)
        self.seeds = [None] * self.num_envs
        self._rngs = [np.random.default_rng() for _ in range(self.num_envs)]

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError(f"reset: unknown options {sorted(options)} (this environment takes none)")
        if seed is not None:
            seeds = list(seed) if isinstance(seed, (list, tuple)) else [
                int(seed) + i for i in range(self.num_envs)]
            if len(seeds) != self.num_envs:
                raise ValueError(f"reset: {len(seeds)} seeds for {self.num_envs} environments")
            self.seeds = seeds
            self._rngs = [np.random.default_rng(s) for s in seeds]
        obs = self._core.reset()
        infos = {}
        if self.kind == "lattice":
            infos = {"state": self._core.states(), "_state": np.ones(self.num_envs, bool)}
        return obs, infos

    def step(self, actions):
        obs, rewards, terminated, truncated, outcomes, final = self._core.step(actions)
        infos = {}
        ended = outcomes != 0
        if ended.any():
            infos["is_success"] = outcomes == 1
            infos["_is_success"] = ended
            infos["reason"] = _REASONS[outcomes]
            infos["_reason"] = ended
            if final.shape[0]:
                infos["final_obs"] = final
                infos["_final_obs"] = ended
        if self.kind == "lattice":
            infos["state"] = self._core.states()
            infos["_state"] = np.ones(self.num_envs, bool)
        return obs, rewards, terminated, truncated, infos

    @property
    def np_random_seeds(self):
        return tuple(self.seeds)

    @property
    def unwrapped(self):
        return self

    def close(self, **kwargs):
        pass


def make_vec(kind, num_envs=1, scene="P1", autoreset_mode="next_step", **params):
    """planbench.make_vec("drive", num_envs=64, scene="P1"): see VecEnv."""
    return VecEnv(kind, scene, num_envs, autoreset_mode=autoreset_mode, **params)
