# pytest under /usr/bin/python3, one ctest a test file (label `python`), on the module in
# build/python. A missing pytest or numpy fails the test (the import fails); a skipped test
# fails it too (FAIL_REGULAR_EXPRESSION): a test that cannot run is never counted as passed.
if(PLANBENCH_PYTHON_MISSING)
  add_test(NAME python_tests COMMAND sh -c "echo 'planbench: ${PLANBENCH_PYTHON_MISSING}'; exit 1")
  set_tests_properties(python_tests PROPERTIES LABELS python)
  return()
endif()
file(GLOB PYTHON_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${PYTHON_TESTS})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME python_${stem}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${stem} PROPERTIES LABELS python TIMEOUT 600
    FAIL_REGULAR_EXPRESSION "[0-9]+ skipped"
    ENVIRONMENT "PYTHONPATH=${PLANBENCH_PYTHON_DIR};PLANBENCH_BINARY=$<TARGET_FILE:planbench>;PLANBENCH_SHARED_DIR=${PLANBENCH_SHARED_DIR};PLANBENCH_SOURCE_DIR=${PLANBENCH_INCLUDE_ROOT}")
endforeach()
