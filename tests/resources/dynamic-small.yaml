# A CI-sized closed-loop experiment (tests/bench/dynamic_experiment_test.cc): the replanning
# executor (astar) and the reactive baseline (dwa) on two dynamic scenes.
format: planbench-experiment/1
name: dynamic-small
seeds: [1, 2]
budget: {time_limit_s: 60}
scenes: [D2, crossing]
methods:
  - method: astar
  - method: dwa
  - method: astar
    label: astar-current
    closed_loop: {prediction: current, replan_period_s: 0.5}
