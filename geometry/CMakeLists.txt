add_library(planbench_geometry
  check_count.cc diff_drive.cc metrics.cc moving.cc pose.cc problem.cc shapes.cc world.cc
  world_moving.cc)
add_library(planbench::geometry ALIAS planbench_geometry)
target_include_directories(planbench_geometry PUBLIC ${PLANBENCH_INCLUDE_ROOT})
target_link_libraries(planbench_geometry PUBLIC Eigen3::Eigen PRIVATE fcl)
