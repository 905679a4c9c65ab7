# libFuzzer targets (cmake -DPLANBENCH_FUZZ=ON with clang; scripts/fuzz TARGET SECONDS runs one
# on its seed corpus, corpus/TARGET). Every library of the build is compiled with
# -fsanitize=fuzzer-no-link,address,undefined (the top-level CMakeLists); the targets link
# libFuzzer's main.
foreach(target scene experiment movingai ros_map policy)
  add_executable(fuzz_${target} ${target}_fuzz.cc)
  target_include_directories(fuzz_${target} PRIVATE ${PLANBENCH_INCLUDE_ROOT})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene PRIVATE planbench::maps)
target_link_libraries(fuzz_movingai PRIVATE planbench::maps)
target_link_libraries(fuzz_ros_map PRIVATE planbench::maps)
target_link_libraries(fuzz_experiment PRIVATE planbench::bench)
# The policy readers alone, not the whole learners library (its agents are not needed here).
target_sources(fuzz_policy PRIVATE ${PLANBENCH_INCLUDE_ROOT}/learners/common/policy_file.cc
  ${PLANBENCH_INCLUDE_ROOT}/learners/tabular/q_table.cc
  ${PLANBENCH_INCLUDE_ROOT}/learners/common/q_network_file.cc)
target_link_libraries(fuzz_policy PRIVATE planbench::maps Eigen3::Eigen)
