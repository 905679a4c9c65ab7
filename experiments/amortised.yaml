# Amortised planning (issues 11, 23): trained once, then planning new queries without learning.
# 30 queries, generated scenes with seeds 2001-2030 that no training used, 5 seeds each:
#   hrl-ddpg with its built-in controller (trained once, at build time, and reused unchanged);
#     its high level still learns on each query, so its query time holds a training;
#   ddpg-amortised (amortised-ddpg.yaml, included): a goal-conditioned ddpg trained once per seed
#     on 8 other generated scenes, each query one noise-free rollout of the loaded actor;
#   rrt-star stopping at its first solution, and astar, the baselines of every query.
# The report's "Amortised planning" section, per query set: success and collisions beside the
# query times, the median ratio to rrt-star's first solution (convergence_time_s) and to astar,
# and the break-even count of a trained policy (training time / time saved per query).
# A method missing from the build is skipped with --allow-missing.
#   planbench run experiments/amortised.yaml --out out/amortised --allow-missing
# Measured 2026-12-21 (the shared 2-core machine, load 4-6, --jobs 1): the 5 trainings and 600
# runs take 175 s, the report with its figures of 30 scenes another 81 s. ddpg-amortised: trained
# in 13-50 s (median 23 s, all converged), solved 122 of 150 held-out runs (27 of 30 queries),
# 27 runs collide; median query time 0.029 s, 3.99 [3.70, 4.37] times rrt-star's first solution
# and 5.92 [4.87, 18.3] times astar's planning time per query, so its training never pays for
# itself against rrt-star. hrl-ddpg: 100 of 150 solved (20 queries; 45 runs infeasible on its
# step-3 lattice, 5 not converged), none colliding, 16.7 [11.0, 22.8] times rrt-star's first
# solution.
format: planbench-experiment/1
name: amortised
seeds: 5
budget: {time_limit_s: 1, memory_limit_mb: 2048}
include: [amortised-ddpg.yaml]
scenes:
  - {generate: {seed: 2001}}
  - {generate: {seed: 2002}}
  - {generate: {seed: 2003}}
  - {generate: {seed: 2004}}
  - {generate: {seed: 2005}}
  - {generate: {seed: 2006}}
  - {generate: {seed: 2007}}
  - {generate: {seed: 2008}}
  - {generate: {seed: 2009}}
  - {generate: {seed: 2010}}
  - {generate: {seed: 2011}}
  - {generate: {seed: 2012}}
  - {generate: {seed: 2013}}
  - {generate: {seed: 2014}}
  - {generate: {seed: 2015}}
  - {generate: {seed: 2016}}
  - {generate: {seed: 2017}}
  - {generate: {seed: 2018}}
  - {generate: {seed: 2019}}
  - {generate: {seed: 2020}}
  - {generate: {seed: 2021}}
  - {generate: {seed: 2022}}
  - {generate: {seed: 2023}}
  - {generate: {seed: 2024}}
  - {generate: {seed: 2025}}
  - {generate: {seed: 2026}}
  - {generate: {seed: 2027}}
  - {generate: {seed: 2028}}
  - {generate: {seed: 2029}}
  - {generate: {seed: 2030}}
methods:
  - {method: hrl-ddpg, budget: {time_limit_s: 60}}
  - {method: rrt-star, label: rrt-star-first, set: {stop_on_first_solution: on}}
  - {method: astar}
