file(GLOB LEARNERS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
planbench_test(learners_tests SOURCES ${LEARNERS_TESTS} LIBS planbench::learners planbench::maps)
add_dependencies(learners_tests planbench)
