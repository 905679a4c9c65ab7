# The paper's claims beyond one scene (issue 23): the Table 1 conditions M1-M6 of table1.yaml
# (q-learning) and table1-hrl.yaml (hrl-ddpg, the paper's agent), each row exactly as there, on
# P1, P2, P3 and ten generated scenes (maps::GenerateRandomScene with its defaults: 200 x 200,
# 6 boxes, 3 circles, start (5, 5), goal (195, 195); seeds 3001-3010, used by no other
# experiment), 10 seeds each. The report's "Claims across scenes" section gives, per claim and
# agent, the verdict on each scene (the tests of the claims section, read on that scene) and the
# number of scenes on which it holds, so that a verdict reads as the scene's or the method's.
#   planbench run experiments/claims-scenes.yaml --out out/claims-scenes --jobs 1
# Measured 2026-12-21 (the shared 2-core machine, load 4-6, a build beside it, --jobs 1): the
# 1560 runs take 13.3 minutes (a q-learning run 0.005-0.54 s, an hrl-ddpg run 0.03-9.8 s of
# planning time), the report with its figures of 13 scenes 50 s. 171 runs do not solve: 140
# infeasible, the goal off the step-3 lattice (M4, M6 and their hrl twins on random-3003 and
# -3004, M3, M4, M6 and theirs on random-3010), and 31 timeouts (hrl-M3, hrl-M4, hrl-M6 on
# random-3009 never converge in 5000 episodes; one hrl-M1 run on random-3005).
format: planbench-experiment/1
name: claims-scenes
seeds: 10                      # seeds 1..10
budget: {time_limit_s: 10, max_episodes: 5000}
scenes:
  - P1
  - P2
  - P3
  - {generate: {seed: 3001}}
  - {generate: {seed: 3002}}
  - {generate: {seed: 3003}}
  - {generate: {seed: 3004}}
  - {generate: {seed: 3005}}
  - {generate: {seed: 3006}}
  - {generate: {seed: 3007}}
  - {generate: {seed: 3008}}
  - {generate: {seed: 3009}}
  - {generate: {seed: 3010}}
methods:
  - {method: q-learning, label: M1, set: {actions: 4, step: 1, headings: 1, potential_field: "off"}}
  - {method: q-learning, label: M2, set: {actions: 8, step: 1, headings: 1, potential_field: "off"}}
  - {method: q-learning, label: M3, set: {actions: 8, step: 3, headings: 1, potential_field: "off"}}
  - {method: q-learning, label: M4, set: {actions: 4, step: 3, headings: 8, potential_field: "off"}}
  - {method: q-learning, label: M5, set: {actions: 4, step: 1, headings: 1, potential_field: "reward+init"}}
  - {method: q-learning, label: M6, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
  - {method: hrl-ddpg, label: hrl-M1, set: {actions: 4, step: 1, headings: 1, potential_field: "off"}}
  - {method: hrl-ddpg, label: hrl-M2, set: {actions: 8, step: 1, headings: 1, potential_field: "off"}}
  - {method: hrl-ddpg, label: hrl-M3, set: {actions: 8, step: 3, headings: 1, potential_field: "off"}}
  - {method: hrl-ddpg, label: hrl-M4, set: {actions: 4, step: 3, headings: 8, potential_field: "off"}}
  - {method: hrl-ddpg, label: hrl-M5, set: {actions: 4, step: 1, headings: 1, potential_field: "reward+init"}}
  - {method: hrl-ddpg, label: hrl-M6, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
