"""planbench.evaluate: a Python agent's runs, recorded as every built-in method's are."""
from . import _core
from .envs import as_scene


def evaluate(policy, scenes, seeds, out, label, train=None, time_limit_s=None,
             max_episodes=None, report=True, **params):
    """Runs `policy` (observation -> action on make("drive")) on every scene and seed through
    the executor of ddpg (the noise-free rollout from the start; its driven trajectory is the
    path) and appends one run record each to out/records.jsonl; out/experiment.json gains the
    label, the scenes and the runs, and (with report) out/report.md is rewritten.

    With `train`, each run first calls train(scene_name, seed, log): the trainer trains its
    agent and reports every episode with log.episode(return_, steps, reached_goal,
    collided=False), which returns True when training must stop. Every eval_interval episodes
    the log rolls `policy` out without noise and applies the common convergence rule (ddpg's:
    convergence_window evaluations reaching the goal with lengths within
    convergence_tolerance); the record then holds the learning curve, the convergence episode
    and time and the training time (planning_time_s), status exact when the rule held, timeout
    otherwise. `params` are the drive environment's and the rule's parameters.

    Returns the records (dicts)."""
    import json

    if isinstance(scenes, (str, _core.Scene)):
        scenes = [scenes]
    if isinstance(seeds, int):
        seeds = [seeds]
    handles = [as_scene(s) for s in scenes]
    texts = _core._evaluate(policy, handles, [int(s) for s in seeds], str(out), str(label),
                            train, params, time_limit_s, max_episodes, bool(report))
    return [json.loads(t) for t in texts]


def report(out):
    """Rewrites out/report.md (and its CSV, logs, figures), as `planbench report out` does;
    returns the number of records it read."""
    return _core._report(str(out))
