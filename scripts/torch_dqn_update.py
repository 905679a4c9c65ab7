#!/usr/bin/env python3
"""Times one DQN update in PyTorch, single thread: the same update as bench/micro/nn_bench.cc's
BM_DqnUpdate (a 3-64-64-8 network, tanh hidden, linear output, float32, batch 64: the target
network's forward pass on the next states, the online forward pass, the Huber loss at the
taken actions, backward, an Adam step), so that the two can be compared in one sitting.

Usage: /usr/bin/python3 scripts/torch_dqn_update.py [--seconds S] [--repetitions N]
Prints updates/s for each repetition and their median, per CPU second (what Google Benchmark's
items_per_second counts, so that a shared machine's load does not favour either side) and per
wall second.
"""
import argparse
import statistics
import time

import torch

IN, HIDDEN, OUT, BATCH, GAMMA = 3, 64, 8, 64, 0.95


def network():
    return torch.nn.Sequential(
        torch.nn.Linear(IN, HIDDEN), torch.nn.Tanh(),
        torch.nn.Linear(HIDDEN, HIDDEN), torch.nn.Tanh(),
        torch.nn.Linear(HIDDEN, OUT))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="time per repetition")
    parser.add_argument("--repetitions", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    online, target = network(), network()
    adam = torch.optim.Adam(online.parameters(), lr=1e-3)
    x = torch.rand(BATCH, IN) * 2 - 1
    x_next = torch.rand(BATCH, IN) * 2 - 1
    action = torch.randint(0, OUT, (BATCH, 1))
    reward = torch.rand(BATCH) * 2 - 1
    not_terminal = (torch.rand(BATCH) >= 0.125).float()

    def update():
        with torch.no_grad():
            y = reward + GAMMA * not_terminal * target(x_next).max(dim=1).values
        q = online(x).gather(1, action).squeeze(1)
        loss = torch.nn.functional.smooth_l1_loss(q, y)  # Huber, delta 1, mean over the batch
        adam.zero_grad(set_to_none=True)
        loss.backward()
        adam.step()

    for _ in range(200):  # warm-up
        update()
    cpu_rates, wall_rates = [], []
    for _ in range(args.repetitions):
        n, wall, cpu = 0, time.perf_counter(), time.process_time()
        while time.perf_counter() - wall < args.seconds:
            for _ in range(100):
                update()
            n += 100
        cpu_rates.append(n / (time.process_time() - cpu))
        wall_rates.append(n / (time.perf_counter() - wall))
        print(f"torch {torch.__version__}, 1 thread: {cpu_rates[-1]:.0f} updates per CPU s, "
              f"{wall_rates[-1]:.0f} per wall s")
    print(f"median: {statistics.median(cpu_rates):.0f} updates per CPU s, "
          f"{statistics.median(wall_rates):.0f} per wall s")


if __name__ == "__main__":
    main()
