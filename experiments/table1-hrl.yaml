# Table 1 of Yu, Su & Liao (2020) with the paper's own agent: hrl-ddpg under the conditions
# M1-M6 on scene P1, 30 seeds each (issue 11). Each row sets exactly table1.yaml's conditions
# (the high level's options are the lattice moves of actions/step/headings, its initial values
# and reward term the potential field's); every other hrl-ddpg parameter keeps its documented
# default (learners/README.md, "hrl-ddpg"), the same for all rows, and lands in every record's
# params. The low level is the default one (low_level, controller).
format: planbench-experiment/1
name: table1-hrl
seeds: 30                      # seeds 1..30
budget: {time_limit_s: 10, max_episodes: 5000}
scenes: [P1]
methods:
  - {method: hrl-ddpg, label: hrl-M1, set: {actions: 4, step: 1, headings: 1, potential_field: "off"}}
  - {method: hrl-ddpg, label: hrl-M2, set: {actions: 8, step: 1, headings: 1, potential_field: "off"}}
  - {method: hrl-ddpg, label: hrl-M3, set: {actions: 8, step: 3, headings: 1, potential_field: "off"}}
  - {method: hrl-ddpg, label: hrl-M4, set: {actions: 4, step: 3, headings: 8, potential_field: "off"}}
  - {method: hrl-ddpg, label: hrl-M5, set: {actions: 4, step: 1, headings: 1, potential_field: "reward+init"}}
  - {method: hrl-ddpg, label: hrl-M6, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
