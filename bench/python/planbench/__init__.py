"""planbench from Python: the suite's scenes, exact collision checks, methods, environments
and run records (CONTRACTS.md, "Python module"). See README.md, "Python module"."""
import json as _json

from . import _core
from ._core import Scene, World, builtin_scenes, load_scene, method_info, methods

__version__ = _core.__version__


def plan(scene, method, seed=1, time_limit_s=None, params=None, max_episodes=None,
         iterations=None, smooth=False, label="", **map_options):
    """One run of a registered method, as `planbench plan SCENE --method M`: the run record
    as a dict. A bad method or parameter raises ValueError with the CLI's message."""
    if int(seed) < 0:
        raise ValueError("seed must be an integer >= 0")
    if not isinstance(scene, _core.Scene):
        scene = _core.load_scene(str(scene), **map_options)
    elif map_options:
        raise ValueError("map options apply to a scene name or file, not a loaded Scene")
    text = _core._plan(scene, method, int(seed), time_limit_s, dict(params or {}),
                       max_episodes, iterations, bool(smooth), label)
    return _json.loads(text)


__all__ = ["Scene", "World", "builtin_scenes", "load_scene", "method_info", "methods", "plan"]
