"""evaluate(env="lattice"): a Python policy on the lattice MDP runs as the lattice learners'
greedy policy, with their path, metrics, status rule, training log and convergence rule."""
import json

import numpy as np
import pytest

import planbench
from conftest import cli

M2 = {"condition": "M2"}  # 8 compass moves of one lattice step: astar's 8-connected moves


def records(d):
    return [json.loads(l) for l in (d / "records.jsonl").read_text().splitlines()]


def compass_moves(**params):
    """{(di, dj): action} of the lattice env, read from the poses it moves between (from the
    open lattice point (10, 10) of P1, where every move is free)."""
    env = planbench.make("lattice", "P1", **params)
    for first in range(env.action_space.n):
        env.reset()
        env.step(first)
        if env._core.pose[:2] == (10.0, 10.0):
            break
    moves = {}
    for a in range(env.action_space.n):
        env.reset()
        env.step(first)
        x0, y0, _ = env._core.pose
        env.step(a)
        x, y, _ = env._core.pose
        moves[(round((x - x0) / 5), round((y - y0) / 5))] = a
    assert len(moves) == env.action_space.n
    return moves


class AstarFollower:
    """A hand-written lattice policy that takes astar's moves on P1: it reads its lattice point
    from the observation's x, y features (scaled to [-1, 1] over the 200-unit bounds) and moves
    to the next point of astar's path. `actions` keeps what it chose."""

    def __init__(self):
        self.astar = planbench.plan("P1", "astar")
        assert self.astar["solved"]
        self.points = np.array([p[:2] for p in self.astar["path"]])
        self.moves = compass_moves(**M2)
        self.actions = []

    def __call__(self, obs):
        xy = (np.asarray(obs[:2], dtype=float) + 1.0) * 100.0
        k = int(np.argmin(np.linalg.norm(self.points - xy, axis=1)))
        di, dj = np.round((self.points[k + 1] - self.points[k]) / 5.0).astype(int)
        a = self.moves[(int(di), int(dj))]
        self.actions.append(a)
        return a


@pytest.fixture(scope="module")
def follower():
    return AstarFollower()


def test_a_policy_taking_astars_moves_has_astars_path_and_metrics(tmp_path, follower):
    out = tmp_path / "astar-moves"
    follower.actions.clear()
    (r,) = planbench.evaluate(follower, "P1", 1, out=out, label="astar-moves", env="lattice",
                              **M2)
    a = follower.astar
    assert r["method"] == "python" and r["status"] == "exact" and r["solved"]
    assert r["path_valid"] and r["reaches_goal"]
    # The same lattice points as astar's path, so the C++ metrics of both records agree.
    assert [p[:2] for p in r["path"]] == [p[:2] for p in a["path"]]
    for metric in ("path_length", "path_steps", "total_corner_rad", "min_clearance"):
        assert r[metric] == pytest.approx(a[metric], rel=1e-12), metric
    assert r["extra"]["greedy_moves"] == a["path_steps"] == len(follower.actions)
    # The cumulative reward is the MDP's for those moves (the C++ reference loop).
    ref = planbench._core._lattice_reference(planbench.load_scene("P1"), M2, follower.actions)
    assert ref["outcomes"][-1] == 1  # the goal
    assert r["cumulative_reward"] == pytest.approx(sum(ref["rewards"]), rel=1e-12)
    assert r["params"]["env"] == "lattice" and r["params"]["condition"] == "M2"
    assert r["params"]["actions"] == "8" and r["params"]["headings"] == "1"
    assert r["note"] == "a Python policy, evaluated without training"
    assert records(out) == [r]
    v = cli("verify", str(out))
    assert v.returncode == 0, v.stdout + v.stderr
    assert "astar-moves" in (out / "report.md").read_text()


def test_a_policy_that_does_not_reach_the_goal_is_approximate_as_a_loaded_one(tmp_path):
    moves = compass_moves(**M2)
    # West from the start at (5, 5) leaves the bounds: a collision on the first move.
    (r,) = planbench.evaluate(lambda obs: moves[(-1, 0)], "P1", 1, out=tmp_path / "w",
                              label="west", env="lattice", **M2)
    assert r["status"] == "approximate" and not r["solved"] and r["path"] == []
    assert "the given policy's greedy rollout does not reach the goal (it collides after 0 " \
           "moves)" in r["note"]
    # North then south, for ever: the rollout stops at the first revisited state.
    seq = {}

    def back_and_forth(obs):
        key = tuple(np.round(obs[:2], 6))
        seq.setdefault(key, moves[(0, 1)] if not seq else moves[(0, -1)])
        return seq[key]

    (r,) = planbench.evaluate(back_and_forth, "P1", 1, out=tmp_path / "w", label="loop",
                              env="lattice", **M2)
    assert r["status"] == "approximate" and "(it loops after 2 moves)" in r["note"]
    v = cli("verify", str(tmp_path / "w"))
    assert v.returncode == 0, v.stdout + v.stderr


@pytest.mark.parametrize("action, why", [
    (8, "returned 8"), (-1, "returned -1"), (1.0, "returned 1.0"), (np.float32(2), "returned"),
    (True, "returned a bool"), ("1", "returned '1'"), (np.array([1, 2]), "returned array"),
    (None, "returned None")])
def test_an_action_that_is_not_an_integer_in_range_raises_value_error(tmp_path, action, why):
    with pytest.raises(ValueError, match=r"integer action in \[0, 8\).*" + why):
        planbench.evaluate(lambda obs: action, "P1", 1, out=tmp_path / "bad", label="bad",
                           env="lattice", report=False, **M2)


def test_numpy_and_zero_d_integers_are_actions(tmp_path):
    moves = compass_moves(**M2)
    north = moves[(0, 1)]
    for i, action in enumerate([np.int64(north), np.array(north), np.uint8(north)]):
        (r,) = planbench.evaluate(lambda obs: action, "P1", 1, out=tmp_path / "ok",
                                  label=f"north{i}", env="lattice", report=False, **M2)
        # North from (5, 5): (5, 30) is the last point clear of the box [0, 40, 120, 55] (the
        # robot's radius is 5 and touching collides), so the 6th move collides.
        assert r["extra"]["greedy_moves"] == 5, r["note"]
        assert "collides after 5 moves" in r["note"]


def test_a_trainer_reports_episodes_and_converges_by_the_lattice_rule(tmp_path, follower):
    calls = []

    def train(scene, seed, log):
        calls.append((scene, seed))
        assert isinstance(log, planbench.LatticeTrainingLog)
        env = planbench.make("lattice", scene, **M2)
        while True:
            obs, _ = env.reset(seed=seed)
            total, steps = 0.0, 0
            while True:
                obs, r, term, trunc, info = env.step(follower(obs))
                total, steps = total + r, steps + 1
                if term or trunc:
                    break
            if log.episode(total, steps, info["is_success"], info["reason"] == "collision"):
                break

    out = tmp_path / "trained"
    (r,) = planbench.evaluate(follower, "P1", 4, out=out, label="trained", env="lattice",
                              train=train, convergence_window=3, **M2)
    assert calls == [("P1", 4)]
    # The greedy path reaches the goal, the same after every episode: the K-run starts at
    # episode 1 and is confirmed at episode 3, when training stops.
    assert r["status"] == "exact" and r["solved"]
    assert r["convergence_episodes"] == 1 and r["extra"]["episodes"] == 3
    assert [e[0] for e in r["learning_curve"]] == [1, 2, 3]
    assert all(e[4] for e in r["learning_curve"])  # every episode reached the goal
    assert r["extra"]["goal_episodes"] == 3 and r["extra"]["total_steps"] == 3 * 64
    assert 0 < r["convergence_time_s"] <= r["extra"]["train_s"] <= r["planning_time_s"]
    assert "final_exploration" not in r["extra"]
    assert r["note"].startswith("converged at episode 1")
    assert r["params"]["convergence_window"] == "3"
    v = cli("verify", str(out))
    assert v.returncode == 0, v.stdout + v.stderr


def test_a_trainer_that_never_converges_times_out_as_the_lattice_learners_do(tmp_path):
    kept = []

    def train(scene, seed, log):
        kept.append(log)
        while not log.episode(-30.0, 1, False, True):
            pass

    (r,) = planbench.evaluate(lambda obs: 4, "P1", 1, out=tmp_path / "t", label="still",
                              env="lattice", train=train, max_episodes=25, **M2)
    assert r["status"] == "timeout" and not r["solved"] and r["path"] == []
    assert r["extra"]["episodes"] == 25 and r["extra"]["collision_episodes"] == 25
    assert r["convergence_episodes"] is None
    assert "the greedy rollout does not reach the goal" in r["note"]
    with pytest.raises(RuntimeError, match="run has ended"):
        kept[0].episode(0.0, 1, False)


def test_report_and_merge_put_a_lattice_policy_beside_q_learning(tmp_path, follower):
    exp = tmp_path / "learners.yaml"
    exp.write_text("format: planbench-experiment/1\nname: lattice\nseeds: 2\n"
                   "budget: {time_limit_s: 5}\nscenes: [P1]\nmethods:\n"
                   "  - {method: q-learning, set: {actions: 8, step: 1, headings: 1}}\n"
                   "  - {method: astar}\n")
    run = tmp_path / "run"
    c = cli("run", str(exp), "--out", str(run), "--jobs", "1")
    assert c.returncode == 0, c.stderr
    py = tmp_path / "py"
    planbench.evaluate(follower, "P1", [1, 2], out=py, label="astar-moves", env="lattice", **M2)
    merged = tmp_path / "merged"
    m = cli("merge", str(run), str(py), "--out", str(merged))
    assert m.returncode == 0, m.stderr
    assert {r["label"] for r in records(merged)} == {"q-learning", "astar", "astar-moves"}
    report = (merged / "report.md").read_text()
    for label in ("q-learning", "astar", "astar-moves"):
        assert f"| {label} " in report, label
    v = cli("verify", str(merged))
    assert v.returncode == 0, v.stdout + v.stderr


def test_one_label_keeps_one_environment_and_settings_are_checked(tmp_path, follower):
    out = tmp_path / "x"
    planbench.evaluate(follower, "P1", [1], out=out, label="a", env="lattice", report=False, **M2)
    with pytest.raises(ValueError, match="env=lattice policy's there, not env=drive"):
        planbench.evaluate(lambda o: np.zeros(2), "P1", [2], out=out, label="a")
    with pytest.raises(ValueError, match="env expects one of: drive, lattice"):
        planbench.evaluate(follower, "P1", [2], out=out, label="b", env="grid")
    with pytest.raises(ValueError, match="condition expects one of"):
        planbench.evaluate(follower, "P1", [2], out=out, label="b", env="lattice",
                           condition="M9")
    with pytest.raises(ValueError, match="lattice: .*actionz"):
        planbench.evaluate(follower, "P1", [2], out=out, label="b", env="lattice", actionz=8)
