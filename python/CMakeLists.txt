# The Python module (`import fuzzygait`), from Debian's pybind11 against Debian's python3 (the one Blender 3.4
# loads modules into). Left out where either is missing, and under the sanitizers and libFuzzer: an
# instrumented module needs its runtime preloaded into Python.
if(FUZZYGAIT_SANITIZE OR FUZZYGAIT_FUZZ)
  return()
endif()
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "fuzzygait: no pybind11 (apt-get install pybind11-dev): the Python module is not built")
  return()
endif()
pybind11_add_module(fuzzygait_python fuzzygait_python.cpp)
set_target_properties(fuzzygait_python PROPERTIES OUTPUT_NAME fuzzygait)
target_link_libraries(fuzzygait_python PRIVATE fuzzygait_gait fuzzygait_motion fuzzygait_world)
set(FUZZYGAIT_PYTHON_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)
set(FUZZYGAIT_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" PARENT_SCOPE)
# Installed beside Debian's own modules, with its type stubs.
install(TARGETS fuzzygait_python LIBRARY DESTINATION lib/python3/dist-packages)
install(FILES fuzzygait.pyi DESTINATION lib/python3/dist-packages)
