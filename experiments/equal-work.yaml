# Equal work (issue 22): planners and learners on one axis of collision checks, the work both
# families spend (geometry/check_count.h), beside the equal-time curves. Every report has the
# section "Equal work" where the records count their checks; this small experiment draws it for
# the README's figure (docs/figures/budget_work_P1.png).
#   planbench run experiments/equal-work.yaml --out out/equal-work --jobs 2
# Measured (2026-12-21, load average 4-8 from builds beside it, --jobs 2): 50 runs in 28 s.
# Fewest checks to 5 of 5 solved within 5% of the best median (340.5, theta-star): bit-star 795,
# theta-star 12880, the learners never (their medians 365-390); to 5 of 5 solved at all:
# bit-star 631, rrt-connect 688, rrt-star 1000, astar 2692, theta-star 12880, q-learning and dqn
# 19358 (all of them their lattice's moves, checked before the first episode), hrl-ddpg 44179,
# ddpg 58265, sst 63096.
format: planbench-experiment/1
name: equal-work
seeds: 5
scenes: [P1]
methods:
  - {method: astar}
  - {method: theta-star}
  - {method: rrt-connect}
  - {method: rrt-star}
  - {method: bit-star}
  - {method: sst}
  - {method: q-learning, label: q-learning-M3, set: {actions: 8, step: 3}}
  - {method: dqn}
  - {method: hrl-ddpg}
  - {method: ddpg, budget: {time_limit_s: 30}}
