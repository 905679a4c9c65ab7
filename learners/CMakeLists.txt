add_library(planbench_learners
  registry.cc
  common/convergence.cc common/exploration.cc common/schedule.cc
  env/lattice_mdp.cc env/potential_field.cc
  tabular/q_learning.cc tabular/q_table.cc)
add_library(planbench::learners ALIAS planbench_learners)
target_link_libraries(planbench_learners PUBLIC planbench::maps)
