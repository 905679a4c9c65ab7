"""planbench.load_scene, World (single and batched), methods and plan."""
import threading

import numpy as np
import pytest

import planbench
from conftest import cli


def test_builtin_scenes_load_with_their_query(p1):
    assert set(planbench.builtin_scenes()) >= {"P1", "P2", "P3"}
    assert p1.name == "P1"
    assert p1.bounds == (200.0, 200.0)
    assert p1.start[:2] == (5.0, 5.0)
    assert p1.robot["radius"] == 5.0
    assert p1.has_query


def test_a_bad_scene_file_raises_value_error_with_the_cli_message(tmp_path):
    import os
    text = open(os.path.join(os.environ["PLANBENCH_SHARED_DIR"], "scenes/P1.yaml")).read()
    lines = text.splitlines()
    line = next(i for i, l in enumerate(lines) if "width: 200" in l)
    lines[line] = lines[line].replace("width: 200", "width: -3")
    bad = tmp_path / "bad.yaml"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError) as err:
        planbench.load_scene(str(bad))
    message = str(err.value)
    assert message.startswith(f"{bad}:{line + 1}:"), message
    r = cli("check", str(bad))
    assert r.returncode == 2
    assert message in r.stderr, (message, r.stderr)


def test_a_missing_file_and_a_mistyped_option_raise_value_error(tmp_path):
    with pytest.raises(ValueError):
        planbench.load_scene(str(tmp_path / "none.yaml"))
    with pytest.raises(ValueError, match="did you mean 'tolerance'"):
        planbench.load_scene("P1", tolerence=3)


def test_a_ros_map_loads_with_the_clis_map_options():
    import os
    ros = os.path.join(os.environ["PLANBENCH_SHARED_DIR"], "data/ros/turtlebot3_world.yaml")
    s = planbench.load_scene(ros, start=(-2, -0.5), goal=(1.5, 0.5), robot_radius=0.105)
    assert s.has_query and s.robot["radius"] == 0.105
    r = planbench.plan(s, "astar")
    assert r["scene"] == s.name and r["method"] == "astar"


def test_world_checks_poses_motions_and_arcs(p1):
    w = planbench.World(p1)
    assert w.is_valid(p1.start)
    assert not w.is_valid((1.0, 1.0))  # the disc leaves the bounds
    assert w.clearance(p1.start) == 0.0  # the disc touches the bounds: valid, no clearance
    assert w.clearance((1.0, 100.0)) < 0.0
    assert w.is_motion_valid((5, 5, 0), (5, 20, 0))
    assert not w.is_motion_valid((5, 5), (195, 195))
    assert w.is_arc_valid((5, 5, 0), (1.0, 1.0), 1.0)


def test_batched_checks_agree_with_single_ones(p1):
    w = planbench.World(p1)
    rng = np.random.default_rng(1)
    pts = rng.uniform(0, 200, size=(500, 2))
    poses = np.column_stack([pts, rng.uniform(-3, 3, 500)])
    assert list(w.is_valid_batch(pts)) == [w.is_valid(p) for p in pts]
    assert list(w.is_valid_batch(poses)) == [w.is_valid(p) for p in poses]
    np.testing.assert_array_equal(w.clearance_batch(pts), [w.clearance(p) for p in pts])
    b = pts[::-1].copy()
    assert list(w.is_motion_valid_batch(pts, b)) == [
        w.is_motion_valid(x, y) for x, y in zip(pts, b)]
    wheels = rng.uniform(-10, 10, size=(500, 2))
    assert list(w.is_arc_valid_batch(poses, wheels, 0.5)) == [
        w.is_arc_valid(p, u, 0.5) for p, u in zip(poses, wheels)]
    with pytest.raises(ValueError, match="N x 2 or N x 3"):
        w.is_valid_batch(np.zeros((4, 5)))


def test_batched_checks_release_the_gil(p1):
    w = planbench.World(p1)
    pts = np.random.default_rng(2).uniform(0, 200, size=(200000, 2))
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)

    t = threading.Thread(target=tick)
    t.start()
    try:
        w.clearance_batch(pts)
    finally:
        stop.set()
        t.join()
    # With the GIL held the whole call, the ticker would run only between bytecodes around it.
    assert len(ticks) > 100, len(ticks)


def test_methods_lists_the_registry():
    names = planbench.methods()
    for m in ("astar", "rrt-star", "q-learning", "ddpg"):
        assert m in names
    info = planbench.method_info("rrt-star")
    assert info["anytime"] and "range" in info["params"]


def test_plan_returns_the_record_the_cli_writes(tmp_path, p1):
    r = planbench.plan("P1", "astar", seed=3)
    assert r["solved"] and r["status"] == "exact" and r["seed"] == 3
    out = tmp_path / "run.json"
    c = cli("plan", "P1", "--method", "astar", "--seed", "3", "--json", str(out))
    assert c.returncode == 0, c.stderr
    import json
    cli_record = json.loads(out.read_text())
    for key in ("path", "path_length", "total_corner_rad", "min_clearance", "params", "status"):
        assert r[key] == cli_record[key], key


def test_plan_with_params_and_budget(p1):
    r = planbench.plan(p1, "q-learning", seed=1, params={"actions": 8, "step": 1},
                       max_episodes=3000, time_limit_s=20)
    assert r["params"]["actions"] == "8"
    assert r["max_episodes"] == 3000


def test_a_bad_parameter_raises_with_the_cli_message():
    with pytest.raises(ValueError) as err:
        planbench.plan("P1", "rrt-star", params={"rangee": 3})
    assert "did you mean 'range'" in str(err.value)
    c = cli("plan", "P1", "--method", "rrt-star", "--set", "rangee=3")
    assert c.returncode == 2
    assert str(err.value) in c.stderr, (str(err.value), c.stderr)
    with pytest.raises(ValueError, match="did you mean 'rrt-star'"):
        planbench.plan("P1", "rrt-stra")
