# The learner comparison of Yu, Su & Liao (2020), Figures 8-9: the six learners on P1, 30 seeds,
# each with its documented defaults (planbench list --params). The report compares them with
# the text on Figures 8-9 (planning time, path steps, convergence time, cumulative reward) and
# tests claim 6 of PAPER.md (DDPG-HRL < DDQN < DQN < Q-learning). The paper's "DDPG" there is
# its winner, DDPG with hierarchical RL: our hrl-ddpg.
format: planbench-experiment/1
name: learners
seeds: 30
budget: {time_limit_s: 5, max_episodes: 5000, memory_limit_mb: 2048}
scenes: [P1]
methods:
  - {method: q-learning, set: {actions: 4, step: 3, headings: 8}}   # the conditions of dqn/ddqn (M4), so claim 6 compares learners, not action sets
  - {method: dqn}
  - {method: pdqn}
  - {method: a3c}
  - {method: ddqn}
  - {method: hrl-ddpg}
  # The continuous learner (wheel speeds, exact arcs); it needs more than 5 s: 4-6 s of CPU a run
  # on P1 when the machine is quiet, so 30 s. P2 and P3: experiments/ddpg.yaml, which the main
  # job includes (the same label, so the P1 runs are shared).
  - {method: ddpg, budget: {time_limit_s: 30}}
