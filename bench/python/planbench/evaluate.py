"""planbench.evaluate: a Python agent's runs, recorded as every built-in method's are."""
from . import _core
from .envs import as_scene


def evaluate(policy, scenes, seeds, out, label, train=None, time_limit_s=None,
             max_episodes=None, report=True, env="drive", **params):
    """Runs `policy` on every scene and seed through a built-in learner's executor and appends
    one run record each to out/records.jsonl; out/experiment.json gains the label, the scenes
    and the runs, and (with report) out/report.md is rewritten.

    env="drive" (the default): `policy` maps make("drive")'s observation to 2 wheel speeds and
    runs as ddpg's actor (the noise-free rollout from the start; its driven trajectory is the
    path). env="lattice": `policy` maps make("lattice")'s observation to an action index and runs
    as the lattice learners' greedy policy (q-learning's, dqn's: the greedy rollout from the
    start until the goal, a collision or a revisited state; the path is its lattice poses);
    `params` are then make("lattice")'s (preset, condition, actions, step, headings,
    potential_field, ...). An action that is not an integer in [0, n) raises ValueError.

    With `train`, each run first calls train(scene_name, seed, log): the trainer trains its
    agent and reports every episode with log.episode(return_, steps, reached_goal,
    collided=False), which returns True when training must stop. Drive: every eval_interval
    episodes the log rolls `policy` out without noise and applies ddpg's convergence rule
    (convergence_window evaluations reaching the goal with lengths within
    convergence_tolerance). Lattice: after every episode the log rolls the greedy policy out
    and applies the lattice learners' rule (the greedy path reaches the goal unchanged for
    convergence_window episodes). The record then holds the learning curve, the convergence
    episode and time and the training time (planning_time_s), status exact when the rule held,
    timeout otherwise. Without `train` the status is exact when the rollout reaches the goal,
    approximate otherwise (a loaded policy's rule).

    Returns the records (dicts)."""
    import json

    if isinstance(scenes, (str, _core.Scene)):
        scenes = [scenes]
    if isinstance(seeds, int):
        seeds = [seeds]
    handles = [as_scene(s) for s in scenes]
    texts = _core._evaluate(policy, handles, [int(s) for s in seeds], str(out), str(label),
                            train, str(env), params, time_limit_s, max_episodes, bool(report))
    return [json.loads(t) for t in texts]


def report(out):
    """Rewrites out/report.md (and its CSV, logs, figures), as `planbench report out` does;
    returns the number of records it read."""
    return _core._report(str(out))
