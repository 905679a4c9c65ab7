# The built-in side of the DQN example's report: dqn and q-learning on P1 under the example's
# condition M2 (8 compass actions of one lattice step, headings 1, no potential field), each with
# its own preset otherwise (dqn: gamma 0.95, collision penalty 30, 200 moves, as the example's
# make("lattice", preset="network"); q-learning: its tuned tabular setting), seeds 1-3, as
# bench/python/examples/dqn_lattice.py records its own runs.
#   build/bench/planbench run bench/python/examples/p1_dqn_q_learning.yaml --out out/p1-lattice
format: planbench-experiment/1
name: p1-dqn-q-learning
seeds: 3
budget: {time_limit_s: 10, max_episodes: 5000, memory_limit_mb: 2048}
scenes: [P1]
methods:
  - {method: dqn, set: {actions: 8, step: 1, headings: 1}, budget: {time_limit_s: 60}}
  - {method: q-learning, set: {actions: 8, step: 1, headings: 1}}
