#!/usr/bin/python3
"""Times one DDPG update in PyTorch, the same update as planbench-micro's BM_DdpgUpdate/0:
actor 23-64-64-2 (tanh hidden, tanh output), critic 25-64-64-1 (tanh hidden, linear output),
target networks, batch 64 sampled from a replay of 5000 random transitions, the critic's MSE
(e^2/2) step with Adam, the actor's step through the critic with Adam, Polyak targets
(tau 0.005), float32, one thread. With --td3: twin critics, target smoothing, actor and
targets every second update (BM_DdpgUpdate/1).

Usage: /usr/bin/python3 scripts/torch_ddpg_update.py [--td3] [--updates N] [--repeats R]
Prints the median microseconds per update (wall and process CPU) over R repeats of N updates.
"""
import argparse
import statistics
import time

import torch
import torch.nn as nn


def mlp(i, o):
    return nn.Sequential(nn.Linear(i, 64), nn.Tanh(), nn.Linear(64, 64), nn.Tanh(), nn.Linear(64, o))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--td3", action="store_true")
    ap.add_argument("--updates", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    obs, act, batch, gamma, tau = 23, 2, 64, 0.9, 0.005
    actor, critic1, critic2 = mlp(obs, act), mlp(obs + act, 1), mlp(obs + act, 1)
    actor_t, critic1_t, critic2_t = mlp(obs, act), mlp(obs + act, 1), mlp(obs + act, 1)
    for t, s in ((actor_t, actor), (critic1_t, critic1), (critic2_t, critic2)):
        t.load_state_dict(s.state_dict())
    critics = [critic1, critic2] if args.td3 else [critic1]
    targets = [critic1_t, critic2_t] if args.td3 else [critic1_t]
    opt_a = torch.optim.Adam(actor.parameters(), lr=1e-3)
    opt_c = [torch.optim.Adam(c.parameters(), lr=1e-3) for c in critics]
    n = 5000
    S, S2 = torch.rand(n, obs) * 2 - 1, torch.rand(n, obs) * 2 - 1
    A, R = torch.rand(n, act) * 2 - 1, torch.rand(n, 1) * 2 - 1
    D = torch.zeros(n, 1)
    D[::50] = 1
    delay = 2 if args.td3 else 1
    step = [0]

    def update():
        i = torch.randint(0, n, (batch,))
        s, a, r, s2, d = S[i], A[i], R[i], S2[i], D[i]
        with torch.no_grad():
            a2 = torch.tanh(actor_t(s2))
            if args.td3:
                a2 = (a2 + (0.2 * torch.randn_like(a2)).clamp(-0.5, 0.5)).clamp(-1, 1)
            sa2 = torch.cat([s2, a2], 1)
            q2 = targets[0](sa2)
            for t in targets[1:]:
                q2 = torch.min(q2, t(sa2))
            y = r + gamma * (1 - d) * q2
        sa = torch.cat([s, a], 1)
        for c, o in zip(critics, opt_c):
            loss = 0.5 * ((c(sa) - y) ** 2).mean()
            o.zero_grad()
            loss.backward()
            o.step()
        step[0] += 1
        if step[0] % delay:
            return
        pi = -critic1(torch.cat([s, torch.tanh(actor(s))], 1)).mean()
        opt_a.zero_grad()
        pi.backward()
        opt_a.step()
        with torch.no_grad():
            for t, src in [(actor_t, actor)] + list(zip(targets, critics)):
                for pt, ps in zip(t.parameters(), src.parameters()):
                    pt.mul_(1 - tau).add_(ps, alpha=tau)

    for _ in range(200):  # warm-up
        update()
    times, cpu = [], []
    for _ in range(args.repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(args.updates):
            update()
        times.append((time.perf_counter() - t0) / args.updates * 1e6)
        cpu.append((time.process_time() - c0) / args.updates * 1e6)
    # Wall time, and process CPU time as Google Benchmark's "CPU" column (the same on an idle
    # machine; on a shared one the CPU time is the fairer number).
    print(f"torch {torch.__version__} threads {torch.get_num_threads()} "
          f"{'td3' if args.td3 else 'ddpg'} update: median wall {statistics.median(times):.1f} us, "
          f"cpu {statistics.median(cpu):.1f} us (wall repeats {[round(t, 1) for t in times]})")


if __name__ == "__main__":
    main()
