# The CI experiment (.ci/run, after scripts/test): Tables 1 and 2 with 5 seeds, and the
# planners on P1-P3 with half a second each, so that `planbench verify` can check every
# invariant on real runs (no colliding path, no solved run without a path to the goal, A* on the
# lattice optimum, the report with Table 1 and Table 2) in a few minutes. With 5 seeds the
# claims get verdicts too: 4 against 4 runs is the fewest at which a two-sided Mann-Whitney
# test can reach p < 0.05 (2 / C(8, 4) = 0.029), and 5 leaves room for one run without a value.
#
# The anytime and control planners run on budgets of iterations (README, "Budgets and
# determinism"), each about what half a second allowed on this machine when quiet, with 10 s of
# clock as the safety net: with a fixed seed they find the same paths on a quiet and on a busy
# machine, so that `planbench compare` treats their path metrics and success as regressions
# against .ci/baseline, not as timings. prm-star stays on the clock: its roadmap grows on one
# thread while another looks for a path, so even a budget of work does not fix what it finds.
format: planbench-experiment/1
name: ci
seeds: 5
include: [table1.yaml, table2.yaml]
budget: {time_limit_s: 0.5, memory_limit_mb: 2048}
scenes: [P1, P2, P3]
methods:
  - {method: astar}
  - {method: theta-star}
  - {method: rrt}
  - {method: rrt-star, budget: {iterations: 5000, time_limit_s: 10}}
  - {method: informed-rrt-star, budget: {iterations: 5000, time_limit_s: 10}}
  - {method: prm-star}
  - {method: bit-star, budget: {iterations: 30000, time_limit_s: 10}}
  - {method: sst, budget: {iterations: 15000, time_limit_s: 10}}
