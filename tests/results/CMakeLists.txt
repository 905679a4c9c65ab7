find_package(SQLite3 REQUIRED)
file(GLOB RESULTS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
planbench_test(results_tests SOURCES ${RESULTS_TESTS} LIBS planbench::results SQLite::SQLite3)
