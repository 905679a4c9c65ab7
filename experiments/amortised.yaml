# Amortised planning (issue 11): hrl-ddpg with its built-in controller (trained once, at build
# time, and reused unchanged: no controller training in these runs) plans 30 new queries,
# generated scenes with seeds 2001-2030 that no training used, against rrt-star's time to its
# first solution on the same queries. The report's "Amortised planning" section: per query the
# ratio of hrl-ddpg's planning time to rrt-star's first-solution time (convergence_time_s) and
# the median ratio over the queries with its bootstrap interval. rrt-star stops at its first
# solution, so its runs take milliseconds; hrl-ddpg's high level still learns on each query.
# A method missing from the build is skipped with --allow-missing.
#   planbench run experiments/amortised.yaml --out out/amortised --allow-missing
# Measured (load average 7.9 on the shared 2-core machine, --jobs 1): the 300 runs take 11 s,
# the report with its figures of 30 scenes another 2.2 minutes. hrl-ddpg solved 21 of the 30
# queries (the 9 others: goal unreachable on its step-3 lattice); median ratio of its planning
# time to rrt-star's first solution 40.9 [37.2, 49.1].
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
