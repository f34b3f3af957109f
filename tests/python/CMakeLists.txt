# The Python module's pytest suite, run by CTest with the module built beside the command line.
if(NOT FUZZYGAIT_PYTHON_DIR)
  return()
endif()
add_test(NAME python.pytest
         COMMAND ${FUZZYGAIT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES
  ENVIRONMENT "PYTHONPATH=${FUZZYGAIT_PYTHON_DIR};FUZZYGAIT_CLI=$<TARGET_FILE:fuzzygait>;FUZZYGAIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  TIMEOUT 600)
