"""make_vec: N environments in one call, equal to N single ones under next-step autoreset."""
import threading

import numpy as np
import pytest

import planbench


def single_with_autoreset(env, actions):
    """What Gymnasium's next-step autoreset makes of one environment."""
    obs, _ = env.reset()
    out = []
    pending = False
    for a in actions:
        if pending:
            obs, _ = env.reset()
            r, term, trunc, pending = 0.0, False, False, False
        else:
            obs, r, term, trunc, _ = env.step(a)
            pending = term or trunc
        out.append((obs, r, term, trunc))
    return out


@pytest.mark.parametrize("kind,params", [("drive", {"max_episode_steps": 30}),
                                         ("lattice", {"actions": 8, "max_episode_steps": 25})])
def test_the_vector_env_is_n_single_envs_with_next_step_autoreset(p1, kind, params):
    n, steps = 6, 120
    vec = planbench.make_vec(kind, num_envs=n, scene=p1, **params)
    assert vec.num_envs == n
    assert str(vec.metadata["autoreset_mode"]).lower().replace("_", "").endswith("nextstep")
    rng = np.random.default_rng(9)
    if kind == "drive":
        actions = np.clip(rng.normal(0.4, 0.6, size=(steps, n, 2)), -1, 1)
    else:
        actions = rng.integers(0, 8, size=(steps, n))
    obs, infos = vec.reset(seed=100)
    assert vec.seeds == [100 + i for i in range(n)]
    assert obs.shape == (n, vec.single_observation_space.shape[0]) and obs.dtype == np.float32
    assert vec.observation_space.contains(obs)
    got = []
    for t in range(steps):
        o, r, term, trunc, infos = vec.step(actions[t])
        assert o.dtype == np.float32 and r.dtype == np.float64
        assert term.dtype == bool and trunc.dtype == bool
        if term.any() or trunc.any():
            ended = term | trunc
            assert (infos["_reason"] == ended).all()
            assert set(infos["reason"][ended]) <= {"goal", "collision", "time_limit"}
        got.append((o.copy(), r.copy(), term.copy(), trunc.copy()))
    for i in range(n):
        env = planbench.make(kind, scene=p1, **params)
        want = single_with_autoreset(env, actions[:, i])
        for t in range(steps):
            assert got[t][0][i].tobytes() == want[t][0].tobytes(), (i, t)
            assert got[t][1][i] == want[t][1]
            assert got[t][2][i] == want[t][2] and got[t][3][i] == want[t][3]


def test_vector_steps_release_the_gil(p1):
    vec = planbench.make_vec("drive", num_envs=256, scene=p1)
    vec.reset()
    actions = np.full((256, 2), 0.2)
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)

    t = threading.Thread(target=tick)
    t.start()
    try:
        for _ in range(40):
            vec.step(actions)
    finally:
        stop.set()
        t.join()
    assert len(ticks) > 100


def test_bad_vector_input_raises(p1):
    vec = planbench.make_vec("drive", num_envs=3, scene=p1)
    vec.reset()
    with pytest.raises(ValueError, match="num_envs x 2"):
        vec.step(np.zeros((2, 2)))
    with pytest.raises(ValueError, match="num_envs"):
        planbench.make_vec("drive", num_envs=0, scene=p1)
    lat = planbench.make_vec("lattice", num_envs=2, scene=p1)
    lat.reset()
    with pytest.raises(ValueError, match="not in"):
        lat.step(np.array([0, 9]))


def test_same_step_autoreset_returns_the_first_and_keeps_the_final_observation(p1):
    vec = planbench.make_vec("drive", num_envs=2, scene=p1, autoreset_mode="same_step",
                             max_episode_steps=3)
    assert "same" in str(vec.metadata["autoreset_mode"]).lower().replace("_", "")
    first, _ = vec.reset(seed=0)
    env = planbench.make("drive", scene=p1, max_episode_steps=3)
    env.reset()
    a = np.array([[0.4, 0.5], [0.4, 0.5]])  # forward, turning left, away from the bounds
    for t in range(3):
        obs, r, term, trunc, infos = vec.step(a)
        single = env.step(a[0])
    assert trunc.all() and not term.any()
    assert infos["_final_obs"].all()
    assert infos["final_obs"][0].tobytes() == single[0].tobytes()
    assert obs.tobytes() == first.tobytes()  # reset in the same step
    obs, r, term, trunc, infos = vec.step(a)  # the action counts: a new episode's first step
    env.reset()
    assert obs[0].tobytes() == env.step(a[0])[0].tobytes()


def test_the_sb3_recipe_maps_final_observations(p1):
    import os
    import sys
    sys.path.insert(0, os.path.join(os.environ["PLANBENCH_SOURCE_DIR"], "bench/python/examples"))
    from sb3_vec_env import PlanbenchVecEnv
    venv = PlanbenchVecEnv(planbench.make_vec("drive", num_envs=4, scene=p1,
                                              autoreset_mode="same_step", max_episode_steps=5))
    obs = venv.reset()
    assert obs.shape == (4, 23)
    for _ in range(5):
        obs, rewards, dones, infos = venv.step(np.zeros((4, 2)))
    assert dones.all() and rewards.dtype == np.float32
    assert all(i["TimeLimit.truncated"] and i["terminal_observation"].shape == (23,)
               for i in infos)
    with pytest.raises(ValueError, match="same_step"):
        PlanbenchVecEnv(planbench.make_vec("drive", num_envs=1, scene=p1))
