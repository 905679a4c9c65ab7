# Table 2 of Yu, Su & Liao (2020) with the paper's own agent: hrl-ddpg under the winning
# condition M6 (4 relative options, step 3, 8 headings, potential field) on P1, P2, P3, 30 seeds
# each (issue 11). See table1-hrl.yaml for the parameters every row shares.
format: planbench-experiment/1
name: table2-hrl
seeds: 30                      # seeds 1..30
budget: {time_limit_s: 10, max_episodes: 5000}
scenes: [P1, P2, P3]
methods:
  - {method: hrl-ddpg, label: hrl-M6, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
