include(GoogleTest)

# One test binary per folder; every test gets the shared/ directory and its folder's label.
function(planbench_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PLANBENCH_INCLUDE_ROOT}/tests)
  target_compile_definitions(${name} PRIVATE PLANBENCH_SHARED_DIR="${PLANBENCH_SHARED_DIR}"
    PLANBENCH_TEST_RESOURCES="${PLANBENCH_INCLUDE_ROOT}/tests/resources"
    PLANBENCH_BINARY="$<TARGET_FILE:planbench>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB GEOMETRY_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*_test.cc)
planbench_test(geometry_tests SOURCES ${GEOMETRY_TESTS} LIBS planbench::maps planbench::method)
file(GLOB METHOD_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/method/*_test.cc)
planbench_test(method_tests SOURCES ${METHOD_TESTS} LIBS planbench::method)
file(GLOB MAPS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/maps/*_test.cc)
planbench_test(maps_tests SOURCES ${MAPS_TESTS} LIBS planbench::maps)
file(GLOB BENCH_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_test.cc)
planbench_test(bench_tests SOURCES ${BENCH_TESTS} LIBS planbench::bench)
add_dependencies(bench_tests planbench planbench-micro)
target_compile_definitions(bench_tests PRIVATE PLANBENCH_BUILD_DIR="${CMAKE_BINARY_DIR}")

foreach(folder planners learners results)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# The cluster test (label `cluster`): a real Slurm submission (scripts/slurm-local up first).
# It skips, saying why, when no cluster answers; ctest then lists it as skipped, never passed.
add_executable(cluster_tests bench/cluster/cluster_test.cc)
target_link_libraries(cluster_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest
  GTest::gtest_main)
target_include_directories(cluster_tests PRIVATE ${PLANBENCH_INCLUDE_ROOT}/tests)
target_compile_definitions(cluster_tests PRIVATE PLANBENCH_SOURCE_DIR="${PLANBENCH_INCLUDE_ROOT}"
  PLANBENCH_BINARY="$<TARGET_FILE:planbench>")
add_dependencies(cluster_tests planbench)
add_test(NAME cluster_tests COMMAND cluster_tests)
set_tests_properties(cluster_tests PROPERTIES LABELS cluster TIMEOUT 1800
  SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# The Python module's pytest suite (label `python`), where the module is built.
if(PLANBENCH_PYTHON)
  add_subdirectory(python)
endif()
