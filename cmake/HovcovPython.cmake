# SPDX-License-Identifier: GPL-3.0-or-later
# Finds the Python for the module hovcov (python/) and pybind11. The interpreter is
# Python_EXECUTABLE when given (the wheel backend passes its own), else the first of `python3` on
# PATH and /usr/bin/python3 that imports numpy: a PATH may put first a Python without Debian's
# packages (pyenv, for one), whose module would build but whose tests could not import numpy.
# Sets HOVCOV_PYTHON_FOUND.
set(HOVCOV_PYTHON_FOUND OFF)
if(NOT Python_EXECUTABLE)
  find_program(hovcov_path_python3 NAMES python3 NO_CACHE)
  foreach(candidate ${hovcov_path_python3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE hovcov_numpy_rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(hovcov_numpy_rc EQUAL 0)
        set(Python_EXECUTABLE "${candidate}" CACHE FILEPATH "Python for the hovcov module and its tests")
        break()
      endif()
    endif()
  endforeach()
endif()
if(Python_EXECUTABLE)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.10 CONFIG QUIET)
    if(pybind11_FOUND)
      set(HOVCOV_PYTHON_FOUND ON)
    endif()
  endif()
endif()
