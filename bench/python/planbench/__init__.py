"""planbench from Python: the suite's scenes, exact collision checks, methods, environments
and run records (CONTRACTS.md, "Python module"). See README.md, "Python module"."""
import json as _json

from . import _core
from ._core import (LatticeTrainingLog, Scene, TrainingLog, World, builtin_scenes, load_scene,
                    method_info, methods)
from .envs import DriveEnv, LatticeEnv, make
from .evaluate import evaluate, report
from .spaces import GYMNASIUM
from .vector import VecEnv, make_vec

__version__ = _core.__version__


def plan(scene, method, seed=1, time_limit_s=None, params=None, max_episodes=None,
         iterations=None, smooth=False, label="", **map_options):
    """One run of a registered method, as `planbench plan SCENE --method M`: the run record
    as a dict. A bad method or parameter raises ValueError with the CLI's message."""
    from .envs import as_scene

    if int(seed) < 0:
        raise ValueError("seed must be an integer >= 0")
    text = _core._plan(as_scene(scene, **map_options), method, int(seed), time_limit_s,
                       dict(params or {}), max_episodes, iterations, bool(smooth), label)
    return _json.loads(text)


__all__ = ["DriveEnv", "LatticeEnv", "LatticeTrainingLog", "Scene", "TrainingLog", "VecEnv",
           "World", "GYMNASIUM", "builtin_scenes", "evaluate", "load_scene", "make", "make_vec",
           "method_info", "methods", "plan", "report"]
