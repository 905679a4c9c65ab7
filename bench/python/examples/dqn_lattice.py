"""DQN (Mnih et al. 2015) in PyTorch on planbench's lattice MDP, in CleanRL's habits: one
file, one plain loop, the hyperparameters at the top. The environment is
planbench.make("lattice") under one of Table 1's conditions (default M2: 8 compass actions of
one lattice step) with the DQN family's preset (gamma 0.95, collision penalty 30, episodes cut
at 200 moves); the observation is the state features our dqn's network sees. It trains through
planbench.evaluate(env="lattice"): every episode goes to the lattice learners' training log,
whose convergence rule (the greedy path reaches the goal unchanged for 20 episodes) decides
when it has converged, and the run is recorded beside the built-in dqn and q-learning.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/examples/dqn_lattice.py \\
        --out out/dqn-torch --seeds 1 2 3
    build/bench/planbench run bench/python/examples/p1_dqn_q_learning.yaml --out out/p1-lattice
    build/bench/planbench merge out/p1-lattice out/dqn-torch --out out/p1-dqn

Exploration. On P1 the goal is behind two walls: the start's way north is blocked, and the way
round first moves away from the goal for 24 lattice units. Epsilon-greedy does not get there
(random episodes from the start last 3 moves: most random moves collide; README "Python module"
gives the runs), so the agent explores as our dqn does, by count-based optimism after R-max
(learners/README.md): a (state, action) pair not yet tried is worth the MDP's initial value Q0 = 0
(an upper bound of the true values: returns here are at most about 0), when acting and in the TD
target; the network only fits pairs that were tried. info["state"], the MDP state's index, counts
the tries. On top of that epsilon-greedy, 0.1 to 0 over the first 20% of the steps. Everything
else is DQN: replay, a hard-copied target network, the TD target bootstrapped on truncation (the
episode cap) and not on termination (the goal or a collision). The greedy policy that is
evaluated is a Polyak average of the online network (as dqn's eval_tau), steadier between
updates, taking the lowest-index action within 0.02 of the best (as dqn's greedy_tolerance), so
that the convergence rule sees one path, not the last update's. The learning rate falls
linearly to 0 over the steps (CleanRL's --anneal-lr): once the greedy path reaches the goal, the
updates' noise otherwise keeps trading near-equal paths (on P1, seed 1, without it: the goal in
every one of the last 300 greedy rollouts, never the same path 20 times in a row).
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
    p.add_argument("--seeds", type=int, nargs="+", default=[1])
    p.add_argument("--out", default="out/dqn-torch")
    p.add_argument("--label", default="dqn-torch")
    p.add_argument("--time-limit-s", type=float, default=1200.0)
    # Most early episodes end in a collision within a few moves: the steps, not the episodes,
    # are the budget that matters.
    p.add_argument("--max-episodes", type=int, default=100000)
    p.add_argument("--total-timesteps", type=int, default=60000)
    p.add_argument("--learning-rate", type=float, default=1e-3)
    p.add_argument("--anneal-lr", type=int, default=1,
                   help="1: the learning rate falls linearly to 0 at total-timesteps")
    p.add_argument("--buffer-size", type=int, default=50000)
    p.add_argument("--batch-size", type=int, default=32)
    p.add_argument("--tau", type=float, default=0.01, help="target network's Polyak rate")
    p.add_argument("--target-network-frequency", type=int, default=1)
    p.add_argument("--start-e", type=float, default=0.1)
    p.add_argument("--end-e", type=float, default=0.0)
    p.add_argument("--exploration-fraction", type=float, default=0.2)
    p.add_argument("--optimism-visits", type=int, default=1,
                   help="a pair tried fewer times is worth Q0 (0 = plain epsilon-greedy)")
    p.add_argument("--q0", type=float, default=0.0, help="the optimistic value of untried pairs")
    p.add_argument("--eval-tau", type=float, default=1e-3,
                   help="Polyak rate of the evaluated network per update (1 = the online one)")
    p.add_argument("--greedy-tolerance", type=float, default=0.02,
                   help="the evaluated policy: the lowest-index action within this of the best")
    p.add_argument("--learning-starts", type=int, default=200)
    p.add_argument("--train-frequency", type=int, default=1)
    p.add_argument("--gradient-steps", type=int, default=4, help="updates per training step")
    p.add_argument("--max-grad-norm", type=float, default=10.0)
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--threads", type=int, default=1)
    return p.parse_args(argv)


class QNetwork(nn.Module):
    def __init__(self, obs, actions, hidden):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(obs, hidden), nn.Tanh(), nn.Linear(hidden, hidden),
                                 nn.Tanh(), nn.Linear(hidden, actions))
        # Q = 0 = Q0 everywhere at the start, as an untried pair is valued (and as q-learning's
        # table starts).
        nn.init.zeros_(self.net[-1].weight)
        nn.init.zeros_(self.net[-1].bias)

    def forward(self, x):
        return self.net(x)


class Agent:
    """The networks and tries of one run; `act` is the evaluated greedy policy (the averaged
    network's), `explore` the training one (optimistic about untried pairs)."""

    def __init__(self, n_obs, n_act, n_states, args):
        self.q = QNetwork(n_obs, n_act, args.hidden)
        self.q_target = QNetwork(n_obs, n_act, args.hidden)
        self.q_eval = QNetwork(n_obs, n_act, args.hidden)
        self.q_target.load_state_dict(self.q.state_dict())
        self.q_eval.load_state_dict(self.q.state_dict())
        self.optimizer = torch.optim.Adam(self.q.parameters(), lr=args.learning_rate)
        self.tries = np.zeros((n_states, n_act), np.int64)
        self.visits, self.q0 = args.optimism_visits, args.q0
        self.tolerance = args.greedy_tolerance

    @torch.no_grad()
    def act(self, obs):
        # Many lattice paths are almost equally good: without a tolerance their order of moves
        # trades places with every update, and the convergence rule never sees one path.
        q = self.q_eval(torch.as_tensor(obs).unsqueeze(0))[0]
        return int(torch.nonzero(q >= q.max() - self.tolerance)[0])

    def optimistic(self, q, states):
        """Q-values (N x A) of `states` with every pair tried fewer than `visits` times at Q0."""
        return torch.where(torch.as_tensor(self.tries[states] < self.visits), self.q0, q)

    @torch.no_grad()
    def explore(self, obs, state):
        q = self.q(torch.as_tensor(obs).unsqueeze(0))
        return int(self.optimistic(q, np.array([state])).argmax())


def make_trainer(args, holder):
    """train(scene, seed, log) for planbench.evaluate: DQN's loop, one episode reported at a
    time; it stops when the log says so (converged, or the budget spent)."""

    def train(scene, seed, log):
        random.seed(seed)
        np.random.seed(seed)
        torch.manual_seed(seed)
        rng = np.random.default_rng(seed)
        env = planbench.make("lattice", scene=scene, preset="network", condition=args.condition)
        n_obs, n_act = env.observation_space.shape[0], env.action_space.n
        agent = holder["agent"] = Agent(n_obs, n_act, env.num_states, args)
        gamma = env.discount
        rb_obs = np.zeros((args.buffer_size, n_obs), np.float32)
        rb_next = np.zeros_like(rb_obs)
        rb_act = np.zeros(args.buffer_size, np.int64)
        rb_next_state = np.zeros(args.buffer_size, np.int64)
        rb_rew = np.zeros(args.buffer_size, np.float32)
        rb_done = np.zeros(args.buffer_size, np.float32)
        obs, info = env.reset(seed=seed)
        state = info["state"]
        ep_return, ep_steps = 0.0, 0
        for step in range(args.total_timesteps):
            frac = min(1.0, step / (args.exploration_fraction * args.total_timesteps))
            epsilon = args.start_e + frac * (args.end_e - args.start_e)
            if rng.random() < epsilon:
                action = int(rng.integers(n_act))
            else:
                action = agent.explore(obs, state)
            next_obs, reward, terminated, truncated, info = env.step(action)
            agent.tries[state, action] += 1
            i = step % args.buffer_size
            rb_obs[i], rb_next[i], rb_act[i] = obs, next_obs, action
            rb_next_state[i] = info["state"]
            # Truncation (the episode cap) is not an end of the MDP: its target bootstraps.
            rb_rew[i], rb_done[i] = reward, float(terminated)
            obs, state = next_obs, info["state"]
            ep_return += reward
            ep_steps += 1
            if terminated or truncated:
                if log.episode(ep_return, ep_steps, info["is_success"],
                               info["reason"] == "collision"):
                    return
                obs, info = env.reset()
                state = info["state"]
                ep_return, ep_steps = 0.0, 0
            if args.anneal_lr:
                agent.optimizer.param_groups[0]["lr"] = args.learning_rate * (
                    1.0 - step / args.total_timesteps)
            if step >= args.learning_starts and step % args.train_frequency == 0:
                for _ in range(args.gradient_steps):
                    update(agent, gamma, rng,
                           (rb_obs, rb_next, rb_act, rb_rew, rb_done, rb_next_state),
                           min(step + 1, args.buffer_size), args)
            if step % args.target_network_frequency == 0:
                polyak(agent.q_target, agent.q, args.tau)

    return train


def update(agent, gamma, rng, buffers, size, args):
    rb_obs, rb_next, rb_act, rb_rew, rb_done, rb_next_state = buffers
    idx = rng.integers(0, size, args.batch_size)
    o, n = torch.as_tensor(rb_obs[idx]), torch.as_tensor(rb_next[idx])
    with torch.no_grad():
        # The next state's untried pairs are worth Q0 in the bootstrap too.
        q_next = agent.optimistic(agent.q_target(n), rb_next_state[idx]).max(1).values
        target = torch.as_tensor(rb_rew[idx]) + gamma * q_next * (
            1 - torch.as_tensor(rb_done[idx]))
    value = agent.q(o).gather(1, torch.as_tensor(rb_act[idx]).unsqueeze(1)).squeeze(1)
    loss = F.smooth_l1_loss(value, target)
    agent.optimizer.zero_grad()
    loss.backward()
    nn.utils.clip_grad_norm_(agent.q.parameters(), args.max_grad_norm)
    agent.optimizer.step()
    polyak(agent.q_eval, agent.q, args.eval_tau)


@torch.no_grad()
def polyak(average, net, tau):
    for a, p in zip(average.parameters(), net.parameters()):
        a.mul_(1 - tau).add_(tau * p)


def main(argv=None):
    args = parse_args(argv)
    torch.set_num_threads(args.threads)
    holder = {}
    t0 = time.time()
    records = planbench.evaluate(lambda obs: holder["agent"].act(obs), [args.scene], args.seeds,
                                 out=args.out, label=args.label, env="lattice",
                                 train=make_trainer(args, holder),
                                 time_limit_s=args.time_limit_s,
                                 max_episodes=args.max_episodes, preset="network",
                                 condition=args.condition)
    for r in records:
        print(f"{r['label']} on {r['scene']} ({args.condition}) seed {r['seed']}: {r['status']}, "
              f"{'solved' if r['solved'] else 'not solved'}, "
              f"{r['extra']['greedy_moves']:.0f} moves, return {r['cumulative_reward']:.1f}, "
              f"converged at episode {r['convergence_episodes']} of {r['extra']['episodes']:.0f}, "
              f"{r['extra']['goal_episodes']:.0f} episodes at the goal (first "
              f"{r['extra'].get('first_goal_episode')}), training {r['extra']['train_s']:.1f} s")
    print(f"{len(records)} runs in {time.time() - t0:.1f} s; records in {args.out}/records.jsonl")
    return records


if __name__ == "__main__":
    main()
