# Grid search, OMPL adapters and the Ceres smoother: the only code in planbench that sees OMPL or
# Ceres, both linked PRIVATE so that nothing above this folder includes them.
find_package(ompl REQUIRED PATHS /usr/share/ompl/cmake)
find_package(Ceres REQUIRED)

add_library(planbench_planners
  registry.cc
  grid/astar.cc
  grid/lattice_query.cc
  grid/lazy_lattice.cc
  grid/grid_astar.cc
  grid/theta_star.cc
  reactive/dwa.cc
  sampling/ompl_support.cc
  sampling/geometric_planner.cc
  sampling/plain_ompl.cc
  sampling/control_planner.cc
  smoothing/smoother.cc)
add_library(planbench::planners ALIAS planbench_planners)
target_link_libraries(planbench_planners PUBLIC planbench::maps PRIVATE ${OMPL_LIBRARIES} Ceres::ceres
  Threads::Threads)
target_include_directories(planbench_planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
