# Table 2 of Yu, Su & Liao (2020): the winning condition M6 (40x40x8 states, 4 relative
# actions, step 3, potential field) in the three scenes, 30 seeds each. See table1.yaml for the
# parameters every row shares.
# Note: with step 3 the robot only stands on lattice points congruent to the start modulo 3;
# our P2 (the corridor at x = 100) and P3 (the corridor at y = 100..105) have one-point
# corridors off that sub-lattice, so M6 is provably infeasible there and the runs say so
# (status infeasible, no path) until the scenes are adjusted. The row M6-step1 is M6 with an
# action step of 1, which reaches every lattice point: it shows what the winning condition does
# in P2 and P3 when the sub-lattice restriction is lifted, beside the literal M6.
format: planbench-experiment/1
name: table2
seeds: 30                      # seeds 1..30
budget: {time_limit_s: 10, max_episodes: 5000}
scenes: [P1, P2, P3]
methods:
  - {method: q-learning, label: M6, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
  - {method: q-learning, label: M6-step1, set: {actions: 4, step: 1, headings: 8, potential_field: "reward+init"}}
