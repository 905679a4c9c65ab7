# ddpg on the paper's three scenes beside rrt-star, for the path shapes (total corner) of a
# driven trajectory against a sampled, straight-segment one (learners/README.md, "ddpg:
# measured"; rrt-star with the Ceres smoother there comes from `planbench plan --smooth`: the
# experiment reader refuses `smooth: true` entries in this build). 10 seeds: ddpg converges in about 5-35 s a run on
# the shared 2-core machine (60 s budget, never reached when measured), so the 30 ddpg runs
# take a few minutes; rrt-star gets the 1 s of the main job.
#   planbench run experiments/ddpg.yaml --out out/ddpg --jobs 2
format: planbench-experiment/1
name: ddpg
seeds: 10
budget: {time_limit_s: 1, memory_limit_mb: 2048}
scenes: [P1, P2, P3]
methods:
  - {method: ddpg, budget: {time_limit_s: 60}}
  - {method: rrt-star}
