format: planbench-experiment/1
name: gen
seeds: 3
scenes:
  - generate: {seed: 7, width: 154, height: 80, num_boxes: 4, min_size: 5, max_size: 07,
               start: [5, 5], goal: [90, 70], goal_tolerance: 3, lattice_spacing: 2,
               max_attempts: 50, robot: {radius: 2, wheel_base: 4, max_wheel_speed: 2}}
methods: [{method: theta-star, label: t}]
