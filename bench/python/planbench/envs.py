"""planbench.make: ddpg's drive environment and the lattice MDP of Table 1 as Gymnasium
environments. Each step is one call into C++ (learners/env), which returns Gymnasium's tuple;
nothing of the MDP is computed here."""
import numpy as np

from . import _core
from .spaces import Box, Discrete, Env


def as_scene(scene, **map_options):
    """A Scene from a Scene, a built-in name or a file (planbench.load_scene)."""
    if isinstance(scene, _core.Scene):
        if map_options:
            raise ValueError("map options apply to a scene name or file, not a loaded Scene")
        return scene
    return _core.load_scene(str(scene), **map_options)


def _check_options(options):
    if options:
        raise ValueError(f"reset: unknown options {sorted(options)} (this environment takes none)")


class DriveEnv(Env):
    """ddpg's continuous environment (learners/env/drive_env.h): the scene's robot driven by
    wheel speeds, action (v_l, v_r) in [-1, 1]^2 of max_wheel_speed held for dt seconds.
    `terminated` at the goal or a collision, `truncated` after max_episode_steps; the
    observation is DriveEnv::Observe's (float32): distance, bearing, heading error, wheels,
    rays. Parameters as ddpg's environment parameters (`planbench list --params`)."""

    metadata = {"render_modes": []}

    def __init__(self, scene, **params):
        self.scene = as_scene(scene)
        self.params = dict(params)
        self._core = _core.DriveCore(self.scene, self.params)
        self.observation_space = Box(self._core.observation_low, self._core.observation_high,
                                     dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        self.max_episode_steps = self._core.max_episode_steps
        # One call into C++ a step: the core's step is the environment's.
        self.step = self._core.step

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        _check_options(options)
        return self._core.reset(), {}

    def step(self, action):  # replaced per instance by the core's (see __init__)
        return self._core.step(action)

    @property
    def pose(self):
        """(x, y, theta) of the robot."""
        return self._core.pose

    @property
    def observation_layout(self):
        return self._core.observation_layout


class LatticeEnv(Env):
    """The lattice MDP of the grid learners (learners/env/lattice_mdp.h) under Table 1's
    conditions: `Discrete` actions (4 or 8 compass or heading-relative moves of `step` lattice
    units), the observation the DQN family's state features (float32), info["state"] the
    state's index. `preset` tabular (q-learning's defaults) or network (the DQN family's),
    `condition` M1..M6, then any lattice learner parameter (actions, step, headings,
    potential_field, rewards, max_episode_steps)."""

    metadata = {"render_modes": []}

    def __init__(self, scene, **params):
        self.scene = as_scene(scene)
        self.params = dict(params)
        self._core = _core.LatticeCore(self.scene, self.params)
        n = self._core.observation_size
        self.observation_space = Box(-1.0, 1.0, shape=(n,), dtype=np.float32)
        self.action_space = Discrete(self._core.num_actions)
        self.max_episode_steps = self._core.max_episode_steps
        # The MDP's gamma (the preset's, or discount=): an agent bootstraps with the one its
        # built-in counterpart uses.
        self.discount = self._core.discount
        self.step = self._core.step

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        _check_options(options)
        return self._core.reset()

    def step(self, action):  # replaced per instance by the core's (see __init__)
        return self._core.step(action)

    @property
    def state(self):
        return self._core.state

    @property
    def num_states(self):
        return self._core.num_states


_KINDS = {"drive": DriveEnv, "lattice": LatticeEnv}


def make(kind, scene="P1", **params):
    """planbench.make("drive", scene="P1", dt=0.5) or make("lattice", scene="P1", actions=8)."""
    if kind not in _KINDS:
        raise ValueError(f"unknown environment '{kind}' (valid: {', '.join(_KINDS)})")
    return _KINDS[kind](scene, **params)
