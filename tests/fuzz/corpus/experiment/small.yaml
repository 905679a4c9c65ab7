format: planbench-experiment/1
name: small
seeds: [1, 2]
budget: {time_limit_s: 0.5, max_episodes: 100, memory_limit_mb: 512}
scenes: [P1, {generate: {seed: 3, num_boxes: 2, num_circles: 1}, name: g3}]
methods:
  - {method: astar}
  - {method: q-learning, label: M1, set: {actions: 4, step: 1}, budget: {time_limit_s: 1}}
  - {method: rrt, smooth: true}
