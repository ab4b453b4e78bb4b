# The Python package (python/CMakeLists.txt): FINGERGAIT_BUILD_PYTHON, on by default when
# pybind11 (Debian's pybind11-dev) and a Python 3 interpreter with its headers are found,
# and never in a sanitizer or fuzzing build (an instrumented extension module would need
# the sanitizer runtime preloaded into the interpreter).
#
# The interpreter: Python3_EXECUTABLE when given (pip install passes its own, so a virtual
# environment gets a module for its interpreter), else Debian's /usr/bin/python3, whose
# python3-numpy and python3-pytest the package is tested with (a python3 found earlier on
# PATH, pyenv's for instance, has neither), else whatever FindPython3 finds.
set(FINGERGAIT_PYTHON_AVAILABLE OFF)
if(NOT FINGERGAIT_SANITIZE AND NOT FINGERGAIT_FUZZ)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the package is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
    if(pybind11_FOUND)
      set(FINGERGAIT_PYTHON_AVAILABLE ON)
    endif()
  endif()
endif()
option(FINGERGAIT_BUILD_PYTHON "Build the Python package fingergait (pybind11)"
       ${FINGERGAIT_PYTHON_AVAILABLE})
if(FINGERGAIT_BUILD_PYTHON AND NOT FINGERGAIT_PYTHON_AVAILABLE)
  message(FATAL_ERROR "FINGERGAIT_BUILD_PYTHON needs pybind11 and Python 3 with its headers "
                      "(pybind11-dev, python3-dev; scripts/install_deps.sh), outside sanitizer "
                      "and fuzzing builds")
endif()
