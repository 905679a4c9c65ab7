# ddpg on the paper's three scenes beside rrt-star with and without the Ceres smoother, for the
# path shapes (total corner) of a driven trajectory against a sampled, straight-segment one
# (learners/README.md, "ddpg: measured"). 10 seeds: ddpg converges in about 3-5 s of CPU a run
# (12-37 s wall on the shared 2-core machine at a load of ~10, where 1 of 30 runs hit the 60 s
# budget), so the 30 ddpg runs take a few minutes; rrt-star gets the 1 s of the main job.
#   planbench run experiments/ddpg.yaml --out out/ddpg --jobs 2
format: planbench-experiment/1
name: ddpg
seeds: 10
budget: {time_limit_s: 1, memory_limit_mb: 2048}
scenes: [P1, P2, P3]
methods:
  - {method: ddpg, budget: {time_limit_s: 60}}
  - {method: rrt-star}
  - {method: rrt-star, label: rrt-star-smooth, smooth: true}
