add_library(planbench_planners registry.cc)
add_library(planbench::planners ALIAS planbench_planners)
target_link_libraries(planbench_planners PUBLIC planbench::maps)
