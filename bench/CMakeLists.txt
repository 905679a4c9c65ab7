add_library(planbench_bench commands.cc movingai_command.cc record.cc registry.cc scene_options.cc)
add_library(planbench::bench ALIAS planbench_bench)
target_link_libraries(planbench_bench PUBLIC planbench::maps planbench::planners planbench::learners nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11)

add_executable(planbench main.cc)
target_link_libraries(planbench PRIVATE planbench::bench CLI11::CLI11)

add_executable(planbench-micro micro/geometry_bench.cc micro/maps_bench.cc micro/planners_bench.cc)
target_link_libraries(planbench-micro PRIVATE planbench::maps planbench::planners benchmark::benchmark_main)
target_compile_definitions(planbench-micro PRIVATE PLANBENCH_SHARED_DIR="${PLANBENCH_SHARED_DIR}")
