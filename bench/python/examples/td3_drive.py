"""TD3 (Fujimoto, van Hoof & Meger 2018) in PyTorch on planbench's drive environment, in
CleanRL's habits: one file, one plain loop, the hyperparameters at the top. It trains through
planbench.make("drive"), reports each episode to planbench.evaluate's training log (the common
convergence rule decides when it has converged) and is recorded as a run of its own label, so
that `planbench merge` puts it beside ddpg and rrt-star in one report.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/examples/td3_drive.py \
        --out out/td3 --seeds 1 2 3 4 5
    build/bench/planbench run bench/python/examples/p1_ddpg_rrt_star.yaml --out out/p1-builtin
    build/bench/planbench merge out/p1-builtin out/td3 --out out/p1-td3

The hyperparameters are ddpg's defaults (learners/ddpg/ddpg_agent.h, itself TD3 by default:
twin critics, target smoothing, a delayed actor), so both learn the same MDP the same way.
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
    p.add_argument("--seeds", type=int, nargs="+", default=[1])
    p.add_argument("--out", default="out/td3")
    p.add_argument("--label", default="td3-torch")
    p.add_argument("--total-timesteps", type=int, default=60000)
    p.add_argument("--time-limit-s", type=float, default=300.0)
    p.add_argument("--learning-rate", type=float, default=1e-3)
    p.add_argument("--buffer-size", type=int, default=200000)
    p.add_argument("--gamma", type=float, default=0.9)
    p.add_argument("--tau", type=float, default=0.005)
    p.add_argument("--batch-size", type=int, default=64)
    p.add_argument("--policy-noise", type=float, default=0.2)
    p.add_argument("--noise-clip", type=float, default=0.5)
    p.add_argument("--exploration-noise", type=float, default=0.3)
    p.add_argument("--exploration-noise-end", type=float, default=0.05)
    p.add_argument("--noise-decay-steps", type=float, default=20000.0)
    p.add_argument("--learning-starts", type=int, default=1000)
    p.add_argument("--policy-frequency", type=int, default=2)
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--threads", type=int, default=1)
    return p.parse_args(argv)


def mlp(inputs, outputs, hidden):
    return nn.Sequential(nn.Linear(inputs, hidden), nn.Tanh(), nn.Linear(hidden, hidden),
                         nn.Tanh(), nn.Linear(hidden, outputs))


class Actor(nn.Module):
    def __init__(self, obs, hidden):
        super().__init__()
        self.net = mlp(obs, 2, hidden)

    def forward(self, x):
        return torch.tanh(self.net(x))


class QNetwork(nn.Module):
    def __init__(self, obs, hidden):
        super().__init__()
        self.net = mlp(obs + 2, 1, hidden)

    def forward(self, x, a):
        return self.net(torch.cat([x, a], 1))


class Agent:
    """The networks of one run; `act` is the evaluation policy (the target actor, as ddpg's
    eval_target_actor: a Polyak average, steadier than the online one)."""

    def __init__(self, obs, args):
        self.actor, self.actor_target = Actor(obs, args.hidden), Actor(obs, args.hidden)
        self.qf1, self.qf2 = QNetwork(obs, args.hidden), QNetwork(obs, args.hidden)
        self.qf1_target, self.qf2_target = QNetwork(obs, args.hidden), QNetwork(obs, args.hidden)
        for t, s in ((self.actor_target, self.actor), (self.qf1_target, self.qf1),
                     (self.qf2_target, self.qf2)):
            t.load_state_dict(s.state_dict())
        self.q_optimizer = torch.optim.Adam(
            list(self.qf1.parameters()) + list(self.qf2.parameters()), lr=args.learning_rate)
        self.actor_optimizer = torch.optim.Adam(self.actor.parameters(), lr=args.learning_rate)

    @torch.no_grad()
    def act(self, obs):
        return self.actor_target(torch.as_tensor(obs).unsqueeze(0))[0].numpy()


def make_trainer(args, holder):
    """train(scene, seed, log) for planbench.evaluate: TD3's loop, one episode reported at a
    time; it stops when the log says so (converged, or the budget spent)."""

    def train(scene, seed, log):
        random.seed(seed)
        np.random.seed(seed)
        torch.manual_seed(seed)
        env = planbench.make("drive", scene=scene)
        n_obs = env.observation_space.shape[0]
        agent = holder["agent"] = Agent(n_obs, args)
        rb_obs = np.zeros((args.buffer_size, n_obs), np.float32)
        rb_next = np.zeros_like(rb_obs)
        rb_act = np.zeros((args.buffer_size, 2), np.float32)
        rb_rew = np.zeros(args.buffer_size, np.float32)
        rb_done = np.zeros(args.buffer_size, np.float32)
        rng = np.random.default_rng(seed)
        obs, _ = env.reset(seed=seed)
        ep_return, ep_steps = 0.0, 0
        for global_step in range(args.total_timesteps):
            if global_step < args.learning_starts:
                action = rng.uniform(-1, 1, 2).astype(np.float32)
            else:
                k = global_step - args.learning_starts
                sigma = args.exploration_noise_end + (args.exploration_noise -
                                                      args.exploration_noise_end) * np.exp(
                                                          -k / args.noise_decay_steps)
                with torch.no_grad():
                    action = agent.actor(torch.as_tensor(obs).unsqueeze(0))[0].numpy()
                action = np.clip(action + rng.normal(0, sigma, 2), -1, 1).astype(np.float32)
            next_obs, reward, terminated, truncated, info = env.step(action)
            i = global_step % args.buffer_size
            rb_obs[i], rb_next[i], rb_act[i] = obs, next_obs, action
            rb_rew[i], rb_done[i] = reward, float(terminated)
            obs = next_obs
            ep_return += reward
            ep_steps += 1
            if terminated or truncated:
                if log.episode(ep_return, ep_steps, info["is_success"],
                               info["reason"] == "collision"):
                    return
                obs, _ = env.reset()
                ep_return, ep_steps = 0.0, 0
            if global_step >= args.learning_starts:
                update(agent, args, global_step, rng,
                       (rb_obs, rb_next, rb_act, rb_rew, rb_done),
                       min(global_step + 1, args.buffer_size))

    return train


def update(agent, args, global_step, rng, buffers, size):
    rb_obs, rb_next, rb_act, rb_rew, rb_done = buffers
    idx = rng.integers(0, size, args.batch_size)
    o, n = torch.as_tensor(rb_obs[idx]), torch.as_tensor(rb_next[idx])
    a, r = torch.as_tensor(rb_act[idx]), torch.as_tensor(rb_rew[idx])
    d = torch.as_tensor(rb_done[idx])
    with torch.no_grad():
        noise = (torch.randn_like(a) * args.policy_noise).clamp(-args.noise_clip, args.noise_clip)
        next_a = (agent.actor_target(n) + noise).clamp(-1, 1)
        q_next = torch.min(agent.qf1_target(n, next_a), agent.qf2_target(n, next_a)).view(-1)
        target = r + (1 - d) * args.gamma * q_next
    q_loss = F.mse_loss(agent.qf1(o, a).view(-1), target) + F.mse_loss(
        agent.qf2(o, a).view(-1), target)
    agent.q_optimizer.zero_grad()
    q_loss.backward()
    agent.q_optimizer.step()
    if global_step % args.policy_frequency == 0:
        actor_loss = -agent.qf1(o, agent.actor(o)).mean()
        agent.actor_optimizer.zero_grad()
        actor_loss.backward()
        agent.actor_optimizer.step()
        with torch.no_grad():
            for t, s in ((agent.actor_target, agent.actor), (agent.qf1_target, agent.qf1),
                         (agent.qf2_target, agent.qf2)):
                for tp, sp in zip(t.parameters(), s.parameters()):
                    tp.mul_(1 - args.tau).add_(args.tau * sp)


def main(argv=None):
    args = parse_args(argv)
    torch.set_num_threads(args.threads)
    holder = {}
    t0 = time.time()
    records = planbench.evaluate(lambda obs: holder["agent"].act(obs), [args.scene], args.seeds,
                                 out=args.out, label=args.label,
                                 train=make_trainer(args, holder),
                                 time_limit_s=args.time_limit_s)
    for r in records:
        length = r["path_length"]
        print(f"{r['label']} on {r['scene']} seed {r['seed']}: {r['status']}, "
              f"{'solved' if r['solved'] else 'not solved'}, "
              f"length {length if length is None else round(length, 1)}, "
              f"converged at episode {r['convergence_episodes']}, "
              f"{r['planning_time_s']:.1f} s")
    print(f"{len(records)} runs in {time.time() - t0:.1f} s; records in {args.out}/records.jsonl")
    return records


if __name__ == "__main__":
    main()
