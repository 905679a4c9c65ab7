add_library(planbench_bench commands.cc list_command.cc check_command.cc plan_command.cc experiment.cc experiment_scenes.cc experiment_info.cc movingai_command.cc
  record.cc registry.cc solve.cc closed_loop.cc replanner.cc tracker.cc
  progress.cc record_file.cc report.cc run_child.cc run_command.cc run_pool.cc runner.cc
  scene_options.cc shard.cc test_methods.cc verify_command.cc
  merge_command.cc slurm_command.cc compare_command.cc train_controller_command.cc)
add_library(planbench::bench ALIAS planbench_bench)
target_link_libraries(planbench_bench PUBLIC planbench::maps planbench::planners planbench::learners planbench::results nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11 yaml-cpp)

add_executable(planbench main.cc)
target_link_libraries(planbench PRIVATE planbench::bench CLI11::CLI11)
target_compile_definitions(planbench PRIVATE PLANBENCH_VERSION="${PROJECT_VERSION}")

add_executable(planbench-micro micro/geometry_bench.cc micro/maps_bench.cc micro/planners_bench.cc
  micro/results_bench.cc micro/runner_bench.cc)
target_link_libraries(planbench-micro PRIVATE planbench::bench planbench::planners benchmark::benchmark_main)
target_compile_definitions(planbench-micro PRIVATE PLANBENCH_SHARED_DIR="${PLANBENCH_SHARED_DIR}")
# The learners' micro-benchmarks (the lattice MDP step, Q-learning episodes).
target_sources(planbench-micro PRIVATE micro/learners_bench.cc)
target_link_libraries(planbench-micro PRIVATE planbench::learners)
# The networks' micro-benchmarks (forward + backward pass, one DQN training step).
target_sources(planbench-micro PRIVATE micro/nn_bench.cc)
# The continuous learner's micro-benchmarks (DriveEnvStep, DdpgUpdate).
target_sources(planbench-micro PRIVATE micro/ddpg_bench.cc)
# The closed loop: one control step among five movers, one dwa decision (issue 20).
target_sources(planbench-micro PRIVATE micro/closed_loop_bench.cc)
# a3c's workers: environment steps and updates a second with 1 and 2 threads.
target_sources(planbench-micro PRIVATE micro/a3c_bench.cc)
# `cmake --install build --prefix DIR`: DIR/bin/planbench knows P1-P3 (compiled in) and finds
# DIR/share/planbench/figures.py.
# The plain OMPL program, one query a process, that scripts/cold-overhead runs beside `planbench
# run` to measure the adapter's cost on a cold query (issue 22).
add_executable(planbench-plain-ompl micro/plain_ompl_main.cc)
target_link_libraries(planbench-plain-ompl PRIVATE planbench::planners)
install(TARGETS planbench planbench-micro RUNTIME DESTINATION bin)
