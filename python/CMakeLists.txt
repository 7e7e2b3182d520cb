# The Python module `foldkit` (docs/python.md), with Debian's pybind11 (pybind11-dev) for
# Debian's python3 (python3-dev; numpy arrays in and out, python3-numpy).
# Debian's python3 unless told otherwise: a pyenv python3 earlier on PATH has neither Debian's
# numpy nor pytest, and would get a module built for its own ABI.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "foldkit: the Python module is not built (needs python3-dev and pybind11-dev: "
                 "scripts/install-deps.sh)")
  return()
endif()
message(STATUS "foldkit: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

# No link-time optimisation: pybind11 would add plain -flto, which optimises only the module's two
# files (the libraries are not LTO objects) and makes GCC warn that it links them serially. A
# defined CMAKE_INTERPROCEDURAL_OPTIMIZATION is pybind11's sign to leave that to the project.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
pybind11_add_module(foldkit_python MODULE foldkit_python.cpp python_calls.cpp)
set_target_properties(foldkit_python PROPERTIES OUTPUT_NAME foldkit
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/package)
target_link_libraries(foldkit_python PRIVATE foldkit_options foldkit_kit foldkit_unfold foldkit_render
  foldkit_layout foldkit_fold foldkit_mesh foldkit_net foldkit_plotter)
# The folder to put on PYTHONPATH to import the built module (tests/python uses it).
set(FOLDKIT_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/package PARENT_SCOPE)
set(FOLDKIT_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

# Installed where Debian's python3 looks for modules under both /usr and /usr/local
# (lib/python3.11/dist-packages), so `cmake --install build` makes `import foldkit` work.
set(FOLDKIT_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
  "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS foldkit_python LIBRARY DESTINATION ${FOLDKIT_PYTHON_INSTALL_DIR})
