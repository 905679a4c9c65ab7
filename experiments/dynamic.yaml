# Closed-loop driving among moving obstacles (issue 20): the replanning executor (astar,
# theta-star, rrt-connect) and the reactive baseline (dwa) on the dynamic scenes. Not part of the
# main job yet.
format: planbench-experiment/1
name: dynamic
seeds: [1, 2, 3, 4, 5]
budget: {time_limit_s: 120}
scenes: [D1, D2, D3, crossing]
methods:
  - method: astar
  - method: theta-star
  - method: rrt-connect
  - method: dwa
