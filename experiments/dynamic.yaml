# Closed-loop driving among moving obstacles (issue 20): the replanning executor (astar,
# theta-star, rrt-connect), the reactive baseline (dwa) and q-learning's static plan driven blind,
# on the dynamic scenes and on generated scenes whose four discs go to and fro on straight lines
# between points of the bounds (DynaBARN's pattern) at 0.25, 0.5 and 1.0 times the robot's top
# speed (10 world units/s), two scenes a speed. Not part of the main job: `scripts/run-benchmark --all` runs it (about 6 minutes
# for D1-D3 and crossing with --jobs 2 on this 2-core machine; rrt-connect's replanning is most of
# it). astar, theta-star and dwa are deterministic: their seeds give the same drive.
format: planbench-experiment/1
name: dynamic
seeds: [1, 2, 3, 4, 5]
budget: {time_limit_s: 120}
scenes:
  - D1
  - D2
  - D3
  - crossing
  - {generate: {seed: 41, num_movers: 4, mover_speed: 2.5, mover_pattern: line}, name: G41-v0.25}
  - {generate: {seed: 42, num_movers: 4, mover_speed: 2.5, mover_pattern: line}, name: G42-v0.25}
  - {generate: {seed: 41, num_movers: 4, mover_speed: 5, mover_pattern: line}, name: G41-v0.5}
  - {generate: {seed: 42, num_movers: 4, mover_speed: 5, mover_pattern: line}, name: G42-v0.5}
  - {generate: {seed: 41, num_movers: 4, mover_speed: 10, mover_pattern: line}, name: G41-v1.0}
  - {generate: {seed: 42, num_movers: 4, mover_speed: 10, mover_pattern: line}, name: G42-v1.0}
methods:
  - method: astar
  - method: theta-star
  - method: rrt-connect
  - method: dwa
  - method: q-learning
