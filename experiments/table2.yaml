# Table 2 of Yu, Su & Liao (2020): the winning condition M6 (40x40x8 states, 4 relative
# actions, step 3, potential field) in the three scenes, 30 seeds each. See table1.yaml for the
# parameters every row shares.
# With step 3 the robot only stands on lattice points congruent to the start modulo 3; P2's and
# P3's corridors hold two and three lattice points (shared/scenes), so literal M6 runs on all
# three scenes. (tests/resources/scenes/sublattice_corridor.yaml keeps a corridor off that
# sub-lattice, where M6 is proved infeasible.)
format: planbench-experiment/1
name: table2
seeds: 30                      # seeds 1..30
budget: {time_limit_s: 10, max_episodes: 5000}
scenes: [P1, P2, P3]
methods:
  - {method: q-learning, label: M6, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
