"""evaluate: a Python policy's records, that `planbench verify` accepts, that `report` shows
beside the built-in methods and that `merge` joins with a `planbench run` directory."""
import json

import numpy as np
import pytest

import planbench
from conftest import cli, follow_descent


def records(d):
    return [json.loads(l) for l in (d / "records.jsonl").read_text().splitlines()]


def test_evaluate_writes_records_that_verify_accepts(tmp_path):
    out = tmp_path / "py"
    recs = planbench.evaluate(follow_descent, ["P1"], [1, 2], out=out, label="descent")
    assert [r["seed"] for r in recs] == [1, 2]
    for r in recs:
        assert r["label"] == "descent" and r["method"] == "python" and r["scene"] == "P1"
        assert r["solved"] and r["status"] == "exact" and r["path_valid"]
        assert r["path_length"] > 190 and r["min_clearance"] > 0
    assert records(out) == recs
    v = cli("verify", str(out))
    assert v.returncode == 0, v.stdout + v.stderr
    assert "descent" in (out / "report.md").read_text()


def test_evaluate_with_a_trainer_follows_the_convergence_rule(tmp_path):
    out = tmp_path / "trained"
    calls = []

    def train(scene, seed, log):
        calls.append((scene, seed))
        env = planbench.make("drive", scene=scene)
        while True:
            obs, _ = env.reset(seed=seed)
            total, steps = 0.0, 0
            while True:
                obs, r, term, trunc, info = env.step(follow_descent(obs))
                total, steps = total + r, steps + 1
                if term or trunc:
                    break
            if log.episode(total, steps, info["is_success"], info["reason"] == "collision"):
                break

    (r,) = planbench.evaluate(follow_descent, "P1", 4, out=out, label="trained", train=train,
                              convergence_window=3, eval_interval=2)
    assert calls == [("P1", 4)]
    assert r["status"] == "exact" and r["solved"]
    assert r["convergence_episodes"] == 2 and r["extra"]["episodes"] == 6
    assert len(r["learning_curve"]) == 6
    assert r["convergence_time_s"] <= r["planning_time_s"]
    assert r["params"]["convergence_window"] == "3"
    v = cli("verify", str(out))
    assert v.returncode == 0, v.stdout + v.stderr


def test_a_trainer_that_never_converges_times_out_at_its_budget(tmp_path):
    def train(scene, seed, log):
        while not log.episode(-1.0, 10, False, True):
            pass

    (r,) = planbench.evaluate(lambda o: np.zeros(2), "P1", 1, out=tmp_path / "t", label="still",
                              train=train, max_episodes=40)
    assert r["status"] == "timeout" and not r["solved"]
    assert r["extra"]["episodes"] == 40


def test_a_training_log_kept_past_its_run_raises_instead_of_crashing(tmp_path):
    kept = []

    def train(scene, seed, log):
        kept.append(log)
        log.episode(0.0, 1, False)

    planbench.evaluate(follow_descent, "P1", 1, out=tmp_path / "k", label="k", train=train,
                       max_episodes=1, report=False)
    with pytest.raises(RuntimeError, match="run has ended"):
        kept[0].episode(0.0, 1, False)
    with pytest.raises(RuntimeError, match="run has ended"):
        kept[0].episodes


def test_report_and_merge_put_the_label_beside_the_built_in_methods(tmp_path):
    exp = tmp_path / "planners.yaml"
    exp.write_text("format: planbench-experiment/1\nname: planners\nseeds: 2\n"
                   "budget: {time_limit_s: 0.5}\nscenes: [P1]\n"
                   "methods:\n  - {method: astar}\n  - {method: rrt-star}\n")
    run = tmp_path / "run"
    c = cli("run", str(exp), "--out", str(run), "--jobs", "1")
    assert c.returncode == 0, c.stderr
    seeds = sorted({r["seed"] for r in records(run)})
    py = tmp_path / "py"
    planbench.evaluate(follow_descent, "P1", seeds, out=py, label="descent")
    assert cli("report", str(py)).returncode == 0
    merged = tmp_path / "merged"
    m = cli("merge", str(run), str(py), "--out", str(merged))
    assert m.returncode == 0, m.stderr
    labels = {r["label"] for r in records(merged)}
    assert labels == {"astar", "rrt-star", "descent"}
    report = (merged / "report.md").read_text()
    for label in labels:
        assert f"| {label} " in report or f"{label} |" in report, label
    v = cli("verify", str(merged))
    assert v.returncode == 0, v.stdout + v.stderr
    # The same runs twice are overlapping shards; another experiment with the same label
    # cannot join either.
    again = tmp_path / "again"
    planbench.evaluate(follow_descent, "P1", seeds, out=again, label="descent", report=False)
    bad = cli("merge", str(py), str(again), "--out", str(tmp_path / "bad"))
    assert bad.returncode == 2 and "overlapping shards" in bad.stderr, bad.stderr
    other = tmp_path / "other"
    planbench.evaluate(follow_descent, "P1", [7], out=other, label="descent", report=False)
    bad = cli("merge", str(py), str(other), "--out", str(tmp_path / "bad2"))
    assert bad.returncode == 2 and "both have label 'descent'" in bad.stderr, bad.stderr


def test_evaluate_refuses_what_verify_would(tmp_path):
    out = tmp_path / "x"
    planbench.evaluate(follow_descent, "P1", [1], out=out, label="a", report=False)
    with pytest.raises(ValueError, match="already holds a on P1 seed 1"):
        planbench.evaluate(follow_descent, "P1", [1], out=out, label="a")
    with pytest.raises(ValueError, match="built-in method"):
        planbench.evaluate(follow_descent, "P1", [1], out=out, label="ddpg")
    with pytest.raises(ValueError, match="did you mean 'dt'"):
        planbench.evaluate(follow_descent, "P1", [2], out=out, label="a", dtt=1)
    with pytest.raises(ValueError, match="2 numbers"):
        planbench.evaluate(lambda o: [1.0], "P1", [3], out=out, label="b")
