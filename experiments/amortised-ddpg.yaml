# Amortised planning with the policy that can amortise (issue 23), included by amortised.yaml:
# a goal-conditioned ddpg trains once per seed on 8 generated scenes (seeds 1-8, as
# generalisation.yaml's train set), under a 300 s budget, and then answers each of the 30
# held-out queries of amortised.yaml (generated scenes 2001-2030, never trained on) with one
# noise-free rollout of the loaded actor: no learning in a query. Its observation (16 range rays,
# the goal's bearing and geodesic distance, DriveEnv) is the same on every 200 x 200 scene, so
# one actor drives them all. Runs alone too:
#   planbench run experiments/amortised-ddpg.yaml --out out/amortised-ddpg
format: planbench-experiment/1
name: amortised-ddpg
seeds: 5
budget: {time_limit_s: 1, memory_limit_mb: 2048}
train_scenes:
  - {generate: {seed: 1}}
  - {generate: {seed: 2}}
  - {generate: {seed: 3}}
  - {generate: {seed: 4}}
  - {generate: {seed: 5}}
  - {generate: {seed: 6}}
  - {generate: {seed: 7}}
  - {generate: {seed: 8}}
test_scenes:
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
  - {method: ddpg, label: ddpg-amortised, budget: {time_limit_s: 300}}
