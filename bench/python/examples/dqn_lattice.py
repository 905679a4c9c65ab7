"""DQN (Mnih et al. 2015) in PyTorch on planbench's lattice MDP, in CleanRL's habits: one
file, one plain loop, the hyperparameters at the top. The environment is
planbench.make("lattice") under one of Table 1's conditions (default M2: 8 compass actions of
one lattice step) with the DQN family's preset (gamma 0.95, collision penalty 30, episodes cut
at 200 moves); the observation is the state features our dqn's network sees.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/examples/dqn_lattice.py --seed 1

It prints the greedy policy's rollout after training: whether it reaches the goal, in how
many moves, and the return.
"""
import argparse
import random
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

import planbench


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scene", default="P1")
    p.add_argument("--condition", default="M2")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--total-timesteps", type=int, default=60000)
    p.add_argument("--learning-rate", type=float, default=1e-3)
    p.add_argument("--buffer-size", type=int, default=50000)
    p.add_argument("--batch-size", type=int, default=64)
    p.add_argument("--target-network-frequency", type=int, default=250)
    p.add_argument("--start-e", type=float, default=1.0)
    p.add_argument("--end-e", type=float, default=0.05)
    p.add_argument("--exploration-fraction", type=float, default=0.5)
    p.add_argument("--learning-starts", type=int, default=1000)
    p.add_argument("--train-frequency", type=int, default=1)
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--threads", type=int, default=1)
    return p.parse_args(argv)


class QNetwork(nn.Module):
    def __init__(self, obs, actions, hidden):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(obs, hidden), nn.Tanh(), nn.Linear(hidden, hidden),
                                 nn.Tanh(), nn.Linear(hidden, actions))

    def forward(self, x):
        return self.net(x)


def greedy_rollout(env, q):
    obs, info = env.reset()
    total, moves = 0.0, 0
    while True:
        with torch.no_grad():
            a = int(q(torch.as_tensor(obs).unsqueeze(0)).argmax())
        obs, r, term, trunc, info = env.step(a)
        total, moves = total + r, moves + 1
        if term or trunc:
            return info, moves, total


def main(argv=None):
    args = parse_args(argv)
    torch.set_num_threads(args.threads)
    random.seed(args.seed)
    np.random.seed(args.seed)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    env = planbench.make("lattice", scene=args.scene, preset="network", condition=args.condition)
    n_obs, n_act = env.observation_space.shape[0], env.action_space.n
    q, q_target = QNetwork(n_obs, n_act, args.hidden), QNetwork(n_obs, n_act, args.hidden)
    q_target.load_state_dict(q.state_dict())
    optimizer = torch.optim.Adam(q.parameters(), lr=args.learning_rate)
    gamma = float(env.params.get("discount", 0.95))
    rb_obs = np.zeros((args.buffer_size, n_obs), np.float32)
    rb_next = np.zeros_like(rb_obs)
    rb_act = np.zeros(args.buffer_size, np.int64)
    rb_rew = np.zeros(args.buffer_size, np.float32)
    rb_done = np.zeros(args.buffer_size, np.float32)
    t0 = time.time()
    obs, _ = env.reset(seed=args.seed)
    episodes = goals = 0
    for step in range(args.total_timesteps):
        frac = min(1.0, step / (args.exploration_fraction * args.total_timesteps))
        epsilon = args.start_e + frac * (args.end_e - args.start_e)
        if rng.random() < epsilon:
            action = int(rng.integers(n_act))
        else:
            with torch.no_grad():
                action = int(q(torch.as_tensor(obs).unsqueeze(0)).argmax())
        next_obs, reward, terminated, truncated, info = env.step(action)
        i = step % args.buffer_size
        rb_obs[i], rb_next[i], rb_act[i] = obs, next_obs, action
        rb_rew[i], rb_done[i] = reward, float(terminated)
        obs = next_obs
        if terminated or truncated:
            episodes += 1
            goals += info["is_success"]
            obs, _ = env.reset()
        if step >= args.learning_starts and step % args.train_frequency == 0:
            idx = rng.integers(0, min(step + 1, args.buffer_size), args.batch_size)
            o, n = torch.as_tensor(rb_obs[idx]), torch.as_tensor(rb_next[idx])
            with torch.no_grad():
                target = torch.as_tensor(rb_rew[idx]) + gamma * q_target(n).max(1).values * (
                    1 - torch.as_tensor(rb_done[idx]))
            value = q(o).gather(1, torch.as_tensor(rb_act[idx]).unsqueeze(1)).squeeze(1)
            loss = F.mse_loss(value, target)
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
        if step % args.target_network_frequency == 0:
            q_target.load_state_dict(q.state_dict())
    info, moves, total = greedy_rollout(env, q)
    print(f"dqn-torch on {args.scene} ({args.condition}), seed {args.seed}: "
          f"{args.total_timesteps} steps, {episodes} episodes ({goals} reached the goal) in "
          f"{time.time() - t0:.1f} s; greedy rollout: {info['reason']}, {moves} moves, "
          f"return {total:.1f}")
    return info, moves, total


if __name__ == "__main__":
    main()
