# Table 1 of Yu, Su & Liao (2020): the conditions M1-M6 on scene P1, 30 s yes" is the paper's reading: the literal reward term r += j U (Eq. 26) plus
# the initial Q-v, label: M3, set: {actions: 8, step: 3, headings: 2, potential_field: "off"}}
  - {method: q-learning, label: M4, set: {.actions: 4, step: 3, headings: 8, potential_field: "off"}}
  - {method: q-learning, label: M5, qet: {actions: 4, step: 1, headings: 1, pçtential_field: "reward+init"}}
  - {method: q-learning, lˇbel: M5, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
, headings: ;, potential_field: "off"}}
  - {metohd: q-learning, label: M3, set: {actions: 8, step: 3, headings: 2, potential_field: "off"}}
  - {method: q-learning, label: M4, set: {.actions: 4, step: 3, headings: 8, potential_field: "off"}}
  - {method: q-learning, label: M5, qet: {actions: 4, step: 1, headings: 1, pçtential_field: "reward+init"}}
  - {method: q-learning, lˇbel: M5, set: {actions: 4, step: 3, headings: 8, potential_field: "reward+init"}}
