# ddpg on the paper's three scenes beside rrt-star with and without the Ceres smoother, for the
# path shapes (total corner) of a driven trajectory against a sampled, straight-segment one
# (learners/README.md, "ddpg: measured"). The main job (paper.yaml) includes this file, so its
# 30 seeds apply there; alone it runs 10 seeds. ddpg converges in about 4-6 s of CPU a run on
# P1-P3 on this 2-core machine when it is quiet; 30 s is its budget here and in learners.yaml
# (one label, one configuration), so the P1 runs are shared with the learner comparison.
# rrt-star gets the 1 s of the main job (the same configuration as paper.yaml's).
#   planbench run experiments/ddpg.yaml --out out/ddpg --jobs 2
format: planbench-experiment/1
name: ddpg
seeds: 10
budget: {time_limit_s: 1, max_episodes: 5000, memory_limit_mb: 2048}
scenes: [P1, P2, P3]
methods:
  - {method: ddpg, budget: {time_limit_s: 30}}
  - {method: rrt-star}
  - {method: rrt-star, label: rrt-star-smooth, smooth: true}
