"""Steps per second of planbench's drive environment from Python: one environment (the
Gymnasium step, reset at each episode's end) and make_vec with 64 environments; run by
scripts/bench-python beside BM_DriveEnvStep. Actions as BM_DriveEnvStep draws them
(uniform in [-0.3, 1], a fixed cycle of 4096)."""
import argparse
import json
import time

import numpy as np

import planbench


def single(seconds):
    env = planbench.make("drive", scene="P1")
    actions = np.random.default_rng(1).uniform(-0.3, 1.0, size=(4096, 2)).astype(np.float32)
    rows = list(actions)
    env.reset()
    step, reset = env.step, env.reset
    n, t0 = 0, time.perf_counter()
    while True:
        for a in rows:
            _, _, term, trunc, _ = step(a)
            if term or trunc:
                reset()
        n += len(rows)
        if time.perf_counter() - t0 >= seconds:
            return n / (time.perf_counter() - t0)


def vector(seconds, num_envs):
    vec = planbench.make_vec("drive", num_envs=num_envs, scene="P1")
    rng = np.random.default_rng(1)
    actions = [rng.uniform(-0.3, 1.0, size=(num_envs, 2)) for _ in range(64)]
    vec.reset(seed=0)
    step = vec.step
    n, t0 = 0, time.perf_counter()
    while True:
        for a in actions:
            step(a)
        n += len(actions) * num_envs
        if time.perf_counter() - t0 >= seconds:
            return n / (time.perf_counter() - t0)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--seconds", type=float, default=3.0)
    p.add_argument("--num-envs", type=int, default=64)
    p.add_argument("--repetitions", type=int, default=3)
    args = p.parse_args()
    one = [single(args.seconds) for _ in range(args.repetitions)]
    vec = [vector(args.seconds, args.num_envs) for _ in range(args.repetitions)]
    print(json.dumps({"single": one, "vector": vec, "num_envs": args.num_envs}))


if __name__ == "__main__":
    main()
