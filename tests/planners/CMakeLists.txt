# Planner tests. The default binary keeps to the issue's claims at a modest cost; the `slow`
# binary runs the full budgets and the 30-seed length-ratio report (ctest -L slow).
file(GLOB PLANNERS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
planbench_test(planners_tests SOURCES ${PLANNERS_TESTS}
  LIBS planbench::planners planbench::bench nlohmann_json::nlohmann_json)
add_dependencies(planners_tests planbench)

# Like planbench_test, with the `slow` label so that the default run (-LE slow) skips it.
file(GLOB PLANNERS_SLOW_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/slow/*_test.cc)
add_executable(planners_slow_tests ${PLANNERS_SLOW_TESTS})
target_link_libraries(planners_slow_tests PRIVATE planbench::planners planbench::bench
  GTest::gtest GTest::gtest_main)
target_include_directories(planners_slow_tests PRIVATE ${PLANBENCH_INCLUDE_ROOT}/tests
  ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(planners_slow_tests PRIVATE
  PLANBENCH_SHARED_DIR="${PLANBENCH_SHARED_DIR}")
gtest_discover_tests(planners_slow_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS slow TIMEOUT 3600)
