# The method vocabulary: the interface every planner and learner implements (Method, MethodInfo,
# MethodResult), its parameters (ParamSet), what it is given and returns (Budget, Status) and
# the two errors of the edges (ConfigError, SystemError). Above geometry/ (a Solve takes a
# geometry::Problem), below everything else.
add_library(planbench_method budget.cc method.cc params.cc)
add_library(planbench::method ALIAS planbench_method)
target_include_directories(planbench_method PUBLIC ${PLANBENCH_INCLUDE_ROOT})
target_link_libraries(planbench_method PUBLIC planbench::geometry)
