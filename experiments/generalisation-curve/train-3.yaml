# generalisation-curve.yaml's ddpg and hrl-ddpg trained on the first 3 generated scenes (seeds
# 1-3; each set holds the smaller ones), tested on the 30 held-out scenes 1001-1030.
format: planbench-experiment/1
name: generalisation-3
seeds: 5
budget: {time_limit_s: 1, memory_limit_mb: 2048}
train_scenes:
  - {generate: {seed: 1}}
  - {generate: {seed: 2}}
  - {generate: {seed: 3}}
test_scenes:
  - {generate: {seed: 1001}}
  - {generate: {seed: 1002}}
  - {generate: {seed: 1003}}
  - {generate: {seed: 1004}}
  - {generate: {seed: 1005}}
  - {generate: {seed: 1006}}
  - {generate: {seed: 1007}}
  - {generate: {seed: 1008}}
  - {generate: {seed: 1009}}
  - {generate: {seed: 1010}}
  - {generate: {seed: 1011}}
  - {generate: {seed: 1012}}
  - {generate: {seed: 1013}}
  - {generate: {seed: 1014}}
  - {generate: {seed: 1015}}
  - {generate: {seed: 1016}}
  - {generate: {seed: 1017}}
  - {generate: {seed: 1018}}
  - {generate: {seed: 1019}}
  - {generate: {seed: 1020}}
  - {generate: {seed: 1021}}
  - {generate: {seed: 1022}}
  - {generate: {seed: 1023}}
  - {generate: {seed: 1024}}
  - {generate: {seed: 1025}}
  - {generate: {seed: 1026}}
  - {generate: {seed: 1027}}
  - {generate: {seed: 1028}}
  - {generate: {seed: 1029}}
  - {generate: {seed: 1030}}
methods:
  - {method: ddpg, label: ddpg-3, budget: {time_limit_s: 300}}
  - {method: hrl-ddpg, label: hrl-ddpg-3, budget: {time_limit_s: 300, max_episodes: 30000}}
