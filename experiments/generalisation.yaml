# Generalisation (issue 11): ddpg and hrl-ddpg train on 8 generated scenes (maps::GenerateRandomScene
# with its defaults: 200 x 200, 6 boxes, 3 circles, start (5, 5), goal (195, 195)), once per seed,
# and then run unchanged on 30 held-out generated scenes (seeds 1001-1030, never trained on).
# astar gives each test scene's optimum (the report's length / A* column) and rrt-star a planner
# beside them. The report's "Generalisation" section: success out of runs, collisions, length over
# the A* optimum, and the training time apart from each query's time. Each training may spend the
# whole 300 s budget on the 8 scenes (the same budget bounds each test run, a rollout of the
# loaded policy: well under a second). hrl-ddpg's Method::Train trains its low level, the hop
# controller, on hops in the 8 train scenes' free space (held-out hops: generated scenes 101-104,
# never 1001-1030), and each test run loads it (controller=FILE) while its high level learns on
# that scene. Its max_episodes bounds the training's hops (the most a seed needed here: 20500)
# and, as one budget, each test run's high-level episodes too (a run that never converges spends
# all 30000: 165 s for one of them). A method missing from the build is skipped with
# --allow-missing.
#   planbench run experiments/generalisation.yaml --out out/generalisation --allow-missing --jobs 2
# Measured with hrl-ddpg trained (load average 3-7 on the shared 2-core machine, --jobs 2):
# 10.5 minutes in all; the five ddpg trainings 11-59 s (all converged), the five hrl-ddpg
# trainings 35-87 s (7000-20500 hops, all reached 99 % held-out), the 600 runs about 4 minutes
# (one hrl-ddpg run 165 s, rrt-star spends its 1 s), the report with its figures of 30 scenes
# the rest. ddpg solved 113 of 150 held-out runs (36 collide), hrl-ddpg 110 of 150, none
# colliding (35 others: goal unreachable on the step-3 lattice; 5 not converged in 30000
# episodes). With the built-in controller instead (before Train) hrl-ddpg solved 115 of 150.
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
  - {method: hrl-ddpg, label: hrl-ddpg-transfer, budget: {time_limit_s: 300, max_episodes: 30000}}
  - {method: astar}
  - {method: rrt-star}
