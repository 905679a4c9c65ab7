"""make("drive") and make("lattice"): Gymnasium's API, determinism, and the same trajectory,
bit for bit, as the C++ environment driven by the C++ loop of the learners."""
import numpy as np
import pytest

import planbench
from planbench import _core
from conftest import follow_descent


def check_api(env, actions):
    """Spaces contain what reset and step return; the tuple's types; termination flags."""
    obs, info = env.reset(seed=7)
    assert isinstance(info, dict)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32
    assert env.observation_space.contains(obs), obs
    ended = None
    for a in actions:
        assert env.action_space.contains(a) or env.action_space.contains(np.asarray(a))
        obs, reward, terminated, truncated, info = env.step(a)
        assert isinstance(obs, np.ndarray) and obs.dtype == np.float32
        assert env.observation_space.contains(obs), obs
        assert isinstance(reward, float)
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        assert isinstance(info, dict)
        if terminated or truncated:
            assert not (terminated and truncated)
            assert info["reason"] in ("goal", "collision", "time_limit")
            assert info["is_success"] == (info["reason"] == "goal")
            assert terminated == (info["reason"] != "time_limit")
            ended = info["reason"]
            break
    return ended


def test_drive_follows_gymnasiums_api(p1):
    env = planbench.make("drive", scene=p1)
    assert env.observation_space.shape == (23,) and env.observation_space.dtype == np.float32
    assert env.action_space.shape == (2,) and env.action_space.dtype == np.float32
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, size=(500, 2)).astype(np.float32)
    assert check_api(env, actions) in ("collision", "time_limit")


def test_drive_ends_at_the_goal_a_collision_and_the_step_limit(p1):
    env = planbench.make("drive", scene=p1)
    obs, _ = env.reset()
    for _ in range(400):
        obs, r, term, trunc, info = env.step(follow_descent(obs))
        if term or trunc:
            break
    assert info == {"is_success": True, "reason": "goal"}, info
    env.reset()
    for _ in range(100):  # full speed into the bounds below the start
        _, _, term, trunc, info = env.step(np.array([-1.0, -1.0]))
        if term:
            break
    assert info["reason"] == "collision" and not info["is_success"]
    short = planbench.make("drive", scene=p1, max_episode_steps=5)
    short.reset()
    for k in range(5):
        _, _, term, trunc, info = short.step(np.array([0.3, -0.3]))  # turn on the spot
    assert trunc and not term and info["reason"] == "time_limit"
    with pytest.raises(RuntimeError, match="reset"):
        short.step(np.array([0.0, 0.0]))


def test_gymnasium_check_env_where_importable(p1):
    if not planbench.GYMNASIUM:
        # Gymnasium is not packaged in Debian 12: the conformance above is what runs here.
        assert planbench.make("drive", scene=p1).observation_space.__class__.__module__ \
            == "planbench.spaces"
        return
    from gymnasium.utils.env_checker import check_env
    check_env(planbench.make("drive", scene=p1), skip_render_check=True)
    check_env(planbench.make("lattice", scene=p1), skip_render_check=True)


def rollout(env, actions, seed):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rewards = []
    for a in actions:
        obs, r, term, trunc, _ = env.step(a)
        out.append(obs)
        rewards.append(r)
        if term or trunc:
            break
    return np.array(out), np.array(rewards)


def test_the_same_seed_gives_the_same_episode(p1):
    actions = np.random.default_rng(3).uniform(-1, 1, size=(300, 2))
    a = rollout(planbench.make("drive", scene=p1), actions, seed=5)
    b = rollout(planbench.make("drive", scene=p1), actions, seed=5)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])


@pytest.mark.parametrize("params", [{}, {"distance": "euclidean", "rays": 8, "dt": 0.25},
                                    {"potential_field": "reward+shaping", "turn_cost": 0.1}])
def test_drive_is_the_cpp_environment_to_the_bit(p1, params):
    rng = np.random.default_rng(11)
    # Mostly forward, so that episodes run long, with some that collide.
    actions = np.clip(rng.normal(0.5, 0.6, size=(400, 2)), -1, 1)
    for start in range(0, 400, 100):
        acts = actions[start:]
        env = planbench.make("drive", scene=p1, **params)
        obs, rewards = rollout(env, acts, seed=0)
        ref = _core._drive_reference(p1, params, acts)
        assert obs.shape == ref["obs"].shape
        assert obs.tobytes() == ref["obs"].tobytes()
        assert rewards.tobytes() == ref["rewards"].tobytes()
        assert env.pose == tuple(ref["poses"][-1])
    # A descent-following episode reaches the goal: the same on both sides.
    env = planbench.make("drive", scene=p1, **params)
    obs, _ = env.reset()
    taken = []
    for _ in range(400):
        a = follow_descent(obs).astype(np.float64)
        taken.append(a)
        obs, _, term, trunc, _ = env.step(a)
        if term or trunc:
            break
    ref = _core._drive_reference(p1, params, np.array(taken))
    assert ref["obs"][-1].tobytes() == obs.tobytes()


def test_float32_actions_are_the_same_as_their_doubles(p1):
    acts = np.random.default_rng(4).uniform(-1, 1, size=(50, 2)).astype(np.float32)
    a = rollout(planbench.make("drive", scene=p1), acts, 0)
    b = rollout(planbench.make("drive", scene=p1), acts.astype(np.float64), 0)
    assert a[0].tobytes() == b[0].tobytes()


def test_bad_environment_input_raises_with_the_message(p1):
    with pytest.raises(ValueError, match="did you mean 'dt'"):
        planbench.make("drive", scene=p1, dtt=0.2)
    with pytest.raises(ValueError, match=r"drive: parameter 'dt' must be in \[0.001, 10\]"):
        planbench.make("drive", scene=p1, dt=-1)
    with pytest.raises(ValueError, match="unknown environment"):
        planbench.make("walk", scene=p1)
    env = planbench.make("drive", scene=p1)
    env.reset()
    with pytest.raises(ValueError, match="2 numbers"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match="did you mean 'actions'"):
        planbench.make("lattice", scene=p1, actoins=8)
    with pytest.raises(ValueError, match="actions"):
        planbench.make("lattice", scene=p1, actions=5)


@pytest.mark.parametrize("params", [{}, {"actions": 8}, {"condition": "M3"},
                                    {"condition": "M4"}, {"condition": "M6"},
                                    {"preset": "network"}])
def test_lattice_is_the_cpp_mdp_to_the_bit(p1, params):
    env = planbench.make("lattice", scene=p1, **params)
    n = env.action_space.n
    assert n in (4, 8)
    rng = np.random.default_rng(5)
    for episode in range(5):
        actions = [int(a) for a in rng.integers(0, n, size=3000)]
        obs, info = env.reset(seed=episode)
        assert env.observation_space.contains(obs)
        states, rewards = [info["state"]], []
        for a in actions:
            obs, r, term, trunc, info = env.step(a)
            assert env.observation_space.contains(obs)
            rewards.append(r)
            if not (term and info["reason"] == "collision"):
                states.append(info["state"])
            if term or trunc:
                break
        ref = _core._lattice_reference(p1, params, actions[:len(rewards)])
        assert states == ref["states"]
        assert np.array(rewards).tobytes() == np.array(ref["rewards"]).tobytes()


def test_lattice_follows_gymnasiums_api(p1):
    env = planbench.make("lattice", scene=p1, condition="M2")
    assert env.action_space.n == 8
    actions = list(np.random.default_rng(1).integers(0, 8, size=5000))
    assert check_api(env, actions) is not None
    goal_env = planbench.make("lattice", scene=p1, max_episode_steps=3)
    goal_env.reset()
    for _ in range(3):
        _, _, term, trunc, info = goal_env.step(1)  # north along the west wall
    assert trunc and info["reason"] == "time_limit"
