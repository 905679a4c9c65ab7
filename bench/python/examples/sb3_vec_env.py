"""Stable-Baselines3's VecEnv over planbench.make_vec (SB3 is not packaged in Debian 12: this
adapter is the documented recipe, not a dependency, and runs without SB3 as a plain class).
SB3 resets an environment in the step that ends its episode and puts the last observation in
infos[i]["terminal_observation"]: make_vec's autoreset_mode="same_step" does exactly that in
C++, so the adapter only reshapes the infos.

    from stable_baselines3 import TD3
    venv = PlanbenchVecEnv(planbench.make_vec("drive", num_envs=8, scene="P1",
                                              autoreset_mode="same_step"))
    TD3("MlpPolicy", venv).learn(50_000)
"""
import numpy as np

try:
    from stable_baselines3.common.vec_env import VecEnv
except ImportError:
    VecEnv = object


class PlanbenchVecEnv(VecEnv):
    def __init__(self, venv):
        if str(venv.metadata["autoreset_mode"]).lower().replace("_", "") not in (
                "samestep", "autoresetmode.samestep"):
            raise ValueError('make the vector env with autoreset_mode="same_step"')
        self.venv = venv
        self._seed = None
        self._actions = None
        if VecEnv is not object:
            super().__init__(venv.num_envs, venv.single_observation_space,
                             venv.single_action_space)
        else:
            self.num_envs = venv.num_envs
            self.observation_space = venv.single_observation_space
            self.action_space = venv.single_action_space

    def reset(self):
        obs, _ = self.venv.reset(seed=self._seed)
        return obs

    def step_async(self, actions):
        self._actions = np.asarray(actions)

    def step_wait(self):
        obs, rewards, terminated, truncated, infos = self.venv.step(self._actions)
        dones = terminated | truncated
        out = [{} for _ in range(self.num_envs)]
        for i in np.flatnonzero(dones):
            out[i] = {"terminal_observation": infos["final_obs"][i].copy(),
                      "TimeLimit.truncated": bool(truncated[i]),
                      "is_success": bool(infos["is_success"][i])}
        return obs, rewards.astype(np.float32), dones, out

    def step(self, actions):
        self.step_async(actions)
        return self.step_wait()

    def close(self):
        self.venv.close()

    def seed(self, seed=None):
        self._seed = seed
        return [None if seed is None else seed + i for i in range(self.num_envs)]

    def get_attr(self, name, indices=None):
        return [getattr(self.venv, name)] * self.num_envs

    def set_attr(self, name, value, indices=None):
        setattr(self.venv, name, value)

    def env_method(self, name, *args, indices=None, **kwargs):
        return [getattr(self.venv, name)(*args, **kwargs)] * self.num_envs

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * self.num_envs
