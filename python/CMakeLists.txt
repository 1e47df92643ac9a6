# The Python module `grasphtk` (pybind11, numpy): thin bindings over the
# room libraries. Built when pybind11, numpy and a Python with its headers
# are found; otherwise skipped with a message.
#
# The Debian interpreter (/usr/bin/python3) is the one python3-pybind11 and
# python3-numpy belong to; another python3 first on PATH (pyenv) would not
# see them, so it is preferred unless Python3_EXECUTABLE is given.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module grasphtk not built: needs python3-dev, python3-pybind11 "
                 "and python3-numpy")
  return()
endif()

# The module is a shared object, so the static rooms it contains must be
# position-independent. Only those rooms are built so; the toolchain's
# default -fPIE code of the others is left as it is. -fPIC alone would let
# every global function be interposed by another shared object, and so
# keep GCC from inlining it within its file; nothing interposes them, and
# with -fno-semantic-interposition the rooms' code stays as the tools' was.
set(ghtk_py_rooms ghtk_decoder ghtk_network ghtk_train ghtk_mmf ghtk_model ghtk_parm ghtk_coding
                  ghtk_wave ghtk_labels ghtk_dict ghtk_slf ghtk_base)
set_target_properties(${ghtk_py_rooms} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(room ${ghtk_py_rooms})
  target_compile_options(${room} PRIVATE -fno-semantic-interposition)
endforeach()

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(grasphtk ${sources})
target_link_libraries(grasphtk PRIVATE ${ghtk_py_rooms})
set_target_properties(grasphtk PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
set(GHTK_PYTHON_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)

# The tests need pytest (python3-pytest) in the same interpreter.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "Python module tests not registered: needs python3-pytest")
else()
  set(GHTK_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)
endif()

# Installed where `python3 -c 'import grasphtk'` finds it with
# PYTHONPATH=PREFIX/lib/python3/dist-packages (Debian's layout).
install(TARGETS grasphtk LIBRARY DESTINATION lib/python3/dist-packages)
