# The tests mirror learners/' folders (a3c/, common/, ddpg/, dqn/, env/, hrl/, nn/, tabular/);
# what several of them share (test_world.h, outcome_cases.h, ddpg_transfer.h) and the test of
# every learner's outcome budget stay here.
file(GLOB_RECURSE LEARNERS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER LEARNERS_TESTS EXCLUDE REGEX "_slow_test\\.cc$")
planbench_test(learners_tests SOURCES ${LEARNERS_TESTS} LIBS planbench::learners planbench::maps
  nlohmann_json::nlohmann_json)
target_include_directories(learners_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(learners_tests planbench)

# Slow learner tests (*_slow_test.cc): one ctest entry with the label `slow`, outside the
# default run (scripts/test runs them with PLANBENCH_SLOW=1).
file(GLOB_RECURSE LEARNERS_SLOW_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/*_slow_test.cc)
add_executable(learners_slow_tests ${LEARNERS_SLOW_TESTS})
target_link_libraries(learners_slow_tests PRIVATE planbench::learners planbench::maps
  GTest::gtest GTest::gtest_main)
target_include_directories(learners_slow_tests PRIVATE ${PLANBENCH_INCLUDE_ROOT}/tests
  ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(learners_slow_tests PRIVATE
  PLANBENCH_SHARED_DIR="${PLANBENCH_SHARED_DIR}"
  PLANBENCH_TEST_RESOURCES="${PLANBENCH_INCLUDE_ROOT}/tests/resources")
add_test(NAME learners_slow_tests COMMAND learners_slow_tests)
set_tests_properties(learners_slow_tests PROPERTIES LABELS slow TIMEOUT 1800)

