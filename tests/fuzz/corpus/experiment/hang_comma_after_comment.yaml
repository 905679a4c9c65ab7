# Table 1 of Yu, Su & Liao (2020): the conditions M1-M6 on scene P1, 30 seeds each.
# Each row sets only the paper's conditions; every other q-learning parameter keeps its
# documented default (learners/tabular/q_learning.h: progress reward gain 1.1, distance cost 1,
# collision penalty 200, gamma 0.99, alpha 1, epsilon 0 with optimistic Q0, one backward replay
# sweep, K = 20), the same for all rows, and lands in every record's params.
# "Potential field: yes" is the paper's reading: the literal reward term r += j U (Eq. 25) plus
# the initial Q-values seeded from U (the "influence value"), attractive (Eq. 24) + repulsive.
, potential_field: "reward+init"}}
  - {method: q-learning, label: M6, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
