# generalisation-curve.yaml's ddpg and hrl-ddpg trained on the first 48 generated scenes (seeds
# 1-48; each set holds the smaller ones), tested on the 30 held-out scenes 1001-1030.
format: planbench-experiment/1
name: generalisation-48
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
  - {generate: {seed: 9}}
  - {generate: {seed: 10}}
  - {generate: {seed: 11}}
  - {generate: {seed: 12}}
  - {generate: {seed: 13}}
  - {generate: {seed: 14}}
  - {generate: {seed: 15}}
  - {generate: {seed: 16}}
  - {generate: {seed: 17}}
  - {generate: {seed: 18}}
  - {generate: {seed: 19}}
  - {generate: {seed: 20}}
  - {generate: {seed: 21}}
  - {generate: {seed: 22}}
  - {generate: {seed: 23}}
  - {generate: {seed: 24}}
  - {generate: {seed: 25}}
  - {generate: {seed: 26}}
  - {generate: {seed: 27}}
  - {generate: {seed: 28}}
  - {generate: {seed: 29}}
  - {generate: {seed: 30}}
  - {generate: {seed: 31}}
  - {generate: {seed: 32}}
  - {generate: {seed: 33}}
  - {generate: {seed: 34}}
  - {generate: {seed: 35}}
  - {generate: {seed: 36}}
  - {generate: {seed: 37}}
  - {generate: {seed: 38}}
  - {generate: {seed: 39}}
  - {generate: {seed: 40}}
  - {generate: {seed: 41}}
  - {generate: {seed: 42}}
  - {generate: {seed: 43}}
  - {generate: {seed: 44}}
  - {generate: {seed: 45}}
  - {generate: {seed: 46}}
  - {generate: {seed: 47}}
  - {generate: {seed: 48}}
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
  - {method: ddpg, label: ddpg-48, budget: {time_limit_s: 300}}
  - {method: hrl-ddpg, label: hrl-ddpg-48, budget: {time_limit_s: 300, max_episodes: 30000}}
