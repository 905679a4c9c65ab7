add_library(planbench_maps generator.cc grid.cc lattice.cc movingai.cc ros_map.cc scene.cc)
add_library(planbench::maps ALIAS planbench_maps)
target_link_libraries(planbench_maps PUBLIC planbench::geometry PRIVATE yaml-cpp)
target_compile_definitions(planbench_maps PRIVATE PLANBENCH_SHARED_DIR="${PLANBENCH_SHARED_DIR}")
