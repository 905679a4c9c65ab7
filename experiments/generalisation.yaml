# Generalisation (issue 11): ddpg and hrl-ddpg train on 8 generated scenes (maps::GenerateRandomScene
# with its defaults: 200 x 200, 6 boxes, 3 circles, start (5, 5), goal (195, 195)), once per seed,
# and then run unchanged on 30 held-out generated scenes (seeds 1001-1030, never trained on).
# astar gives each test scene's optimum (the report's length / A* column) and rrt-star a planner
# beside them. The report's "Generalisation" section: success out of runs, collisions, length over
# the A* optimum, and the training time apart from each query's time. Each training may spend the
# whole 300 s budget on the 8 scenes (the same budget bounds each test run, a rollout of the
# loaded policy: well under a second). hrl-ddpg has no Method::Train: its transferable part is its
# built-in controller (trained on hops of generated scenes 1-8 and held-out 101-104, never on
# 1001-1030), so it runs on each test scene as usual, its high level learning there. A method
# missing from the build is skipped with --allow-missing.
#   planbench run experiments/generalisation.yaml --out out/generalisation --allow-missing --jobs 2
# Measured (load average 8-10 on the shared 2-core machine, --jobs 2): 6.2 minutes in all; the
# five ddpg trainings 28-67 s each (all converged), the 600 runs 1.5 minutes (rrt-star spends
# its 1 s), the report with its figures of 30 scenes 2.5 minutes. ddpg solved 113 of 150
# held-out runs (36 collide), hrl-ddpg 115 of 150 (the 35 others: goal unreachable on the step-3
# lattice).
format: planbench-experiment/1
name: generalisation
seeds: 5
budget: {time_limit_s: 1, memory_limit_mb: 2048}
train_scenes:
  - {generate: {seed: 1}}
  - {generate: {seed: 2}}
  - {generate: {seed: 3}}
  - {generate: {seed: 4}}
  - {generate: {seed: 5}}
  - {generate: {seed: 6}}
  - {generate: {seed: 7}}
  - {generate: {seed: 8}}
test_scenes:
  - {generate: {seed: 1001}}
  - {generate: {seed: 1002}}
  - {generate: {seed: 1003}}
  - {generate: {seed: 1004}}
  - {generate: {seed: 1005}}
  - {generate: {seed: 1006}}
  - {generate: {seed: 1007}}
  - {generate: {seed: 1008}}
  - {generate: {seed: 1009}}
  - {generate: {seed: 1010}}
  - {generate: {seed: 1011}}
  - {generate: {seed: 1012}}
  - {generate: {seed: 1013}}
  - {generate: {seed: 1014}}
  - {generate: {seed: 1015}}
  - {generate: {seed: 1016}}
  - {generate: {seed: 1017}}
  - {generate: {seed: 1018}}
  - {generate: {seed: 1019}}
  - {generate: {seed: 1020}}
  - {generate: {seed: 1021}}
  - {generate: {seed: 1022}}
  - {generate: {seed: 1023}}
  - {generate: {seed: 1024}}
  - {generate: {seed: 1025}}
  - {generate: {seed: 1026}}
  - {generate: {seed: 1027}}
  - {generate: {seed: 1028}}
  - {generate: {seed: 1029}}
  - {generate: {seed: 1030}}
methods:
  - {method: ddpg, label: ddpg-transfer, budget: {time_limit_s: 300}}
  - {method: hrl-ddpg, label: hrl-ddpg-transfer, budget: {time_limit_s: 300}}
  - {method: astar}
  - {method: rrt-star}
