format: planbench-experiment/1
name: worst
seeds: 1
budget: {time_limit_s: 1}
scenes:
  - {generate: {seed: 1, width: 1280, height: 1280, lattice_spacing: 5, num_boxes: 10000, num_circles: 10000, min_size: 0.01, max_size: 0.02, goal: [2.5, 2.5], goal_tolerance: 0.1, max_attempts: 1000}}
methods:
  - {name: astar}
