# a3c beside the DQN family on P1, 30 seeds, each at its defaults (the M4 MDP for a3c, dqn and
# ddqn; M6 for pdqn), plus a3c with one worker: the median convergence time and episodes of
# learners/README.md. Run with --jobs 1 (timings).
format: planbench-experiment/1
name: a3c
seeds: 30
budget: {time_limit_s: 10, max_episodes: 5000, memory_limit_mb: 2048}
scenes: [P1]
methods:
  - {method: a3c}
  - {method: a3c, label: a3c-1-worker, set: {workers: 1}}
  - {method: dqn}
  - {method: ddqn}
  - {method: pdqn}
