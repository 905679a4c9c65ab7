add_library(planbench_learners registry.cc)
add_library(planbench::learners ALIAS planbench_learners)
target_link_libraries(planbench_learners PUBLIC planbench::maps)
