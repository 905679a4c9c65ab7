# Generalisation against the amount of training (issue 23): ddpg and hrl-ddpg's controller
# trained on 3, 6, 12, 24 and 48 generated scenes (generalisation-curve/train-N.yaml, labels
# ddpg-N and hrl-ddpg-N, 5 seeds each: one training per seed and set), every trained policy
# tested on the same 30 held-out generated scenes (seeds 1001-1030, as generalisation.yaml's),
# with astar (each scene's optimum) and rrt-star stopping at its first solution beside. Budgets
# as generalisation.yaml's: 300 s for a training and for a test run, hrl-ddpg's max_episodes
# 30000 bounding both. The report's "Generalisation" table gives, per label, held-out success,
# collisions, length over the A* optimum, query time and training time apart;
# figures/generalisation.png draws held-out success against the number of training scenes, one
# line per method with its 95% interval, rrt-star and astar as horizontal references.
#   planbench run experiments/generalisation-curve.yaml --out out/generalisation-curve --jobs 1
# Not run in full here: 50 trainings (generalisation.yaml's ten on 8 scenes took 11-87 s each)
# and 1800 test runs. docs/unseen-scenes.md gives the slice that was run and its figure.
format: planbench-experiment/1
name: generalisation-curve
seeds: 5
budget: {time_limit_s: 1, memory_limit_mb: 2048}
include:
  - generalisation-curve/train-3.yaml
  - generalisation-curve/train-6.yaml
  - generalisation-curve/train-12.yaml
  - generalisation-curve/train-24.yaml
  - generalisation-curve/train-48.yaml
scenes:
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
  - {method: astar}
  - {method: rrt-star, label: rrt-star-first, set: {stop_on_first_solution: on}}
