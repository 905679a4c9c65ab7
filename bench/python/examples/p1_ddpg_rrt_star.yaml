# The built-in side of the TD3 example's report: ddpg (its default, TD3-style configuration and
# its 30 s budget of experiments/ddpg.yaml) and rrt-star (1 s) on P1, seeds 1-5, as
# bench/python/examples/td3_drive.py records its own runs.
#   build/bench/planbench run bench/python/examples/p1_ddpg_rrt_star.yaml --out out/p1-builtin
format: planbench-experiment/1
name: p1-ddpg-rrt-star
seeds: 5
budget: {time_limit_s: 1, max_episodes: 5000, memory_limit_mb: 2048}
scenes: [P1]
methods:
  - {method: ddpg, budget: {time_limit_s: 30}}
  - {method: rrt-star}
