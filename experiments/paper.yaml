# The main job (scripts/run-benchmark): everything the report compares with the paper, 30 seeds.
#   table1.yaml    Table 1: q-learning under the conditions M1..M6 on P1
#   table2.yaml    Table 2: M6 (and M6 with step 1) on P1, P2, P3
#   table1-hrl.yaml, table2-hrl.yaml   Tables 1 and 2 with hrl-ddpg, the paper's own agent
#   learners.yaml  Figures 8-9: the six learners on P1
#   below          the classical references: grid search and sampling-based planners on P1-P3,
#                  1 s each (the anytime planners use all of it), default parameters
# Methods not in this build make `planbench run` refuse the file; scripts/run-benchmark passes
# --allow-missing, so the report runs what exists and lists what is missing.
format: planbench-experiment/1
name: paper
seeds: 30
include: [table1.yaml, table2.yaml, table1-hrl.yaml, table2-hrl.yaml, learners.yaml]
budget: {time_limit_s: 1, memory_limit_mb: 2048}
scenes: [P1, P2, P3]
methods:
  - {method: astar}
  - {method: theta-star}
  - {method: rrt}
  - {method: rrt-connect}
  - {method: rrt-star}
  - {method: informed-rrt-star}
  - {method: prm-star}
  - {method: bit-star}
  - {method: sst}
