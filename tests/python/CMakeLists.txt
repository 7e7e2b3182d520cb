# The Python module's tests (pytest from Debian's python3-pytest), run by ctest like every
# other test, with the built module first on PYTHONPATH.
execute_process(COMMAND ${FOLDKIT_PYTHON_EXECUTABLE} -c "import pytest, numpy"
  RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "foldkit: the Python tests are skipped (${FOLDKIT_PYTHON_EXECUTABLE} lacks pytest or numpy: "
                 "python3-pytest, python3-numpy)")
  return()
endif()
add_test(NAME python.pytest
  COMMAND ${FOLDKIT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES TIMEOUT 300 LABELS python
  ENVIRONMENT "PYTHONPATH=${FOLDKIT_PYTHON_PACKAGE_DIR};FOLDKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR};FOLDKIT_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
