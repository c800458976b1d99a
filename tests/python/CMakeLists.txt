# SPDX-License-Identifier: GPL-3.0-or-later
# The Python package's pytest suite, one ctest case per test file, against the module in the
# build tree (python/CMakeLists.txt) and the built hovcov-sim (the bit-for-bit checks).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, scipy, shapely, pandas"
                RESULT_VARIABLE hovcov_pytest_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT hovcov_pytest_rc EQUAL 0)
  message(FATAL_ERROR "The Python tests need pytest, SciPy, shapely and pandas for ${Python_EXECUTABLE} "
    "(scripts/install-deps.sh), or configure with -DHOVCOV_BUILD_PYTHON=OFF")
endif()
file(GLOB hovcov_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${hovcov_python_tests})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME python.${stem}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${stem} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HOVCOV_SIM=$<TARGET_FILE:hovcov-sim>;HOVCOV_DATA=${PROJECT_SOURCE_DIR}/data;HOVCOV_BUILD_TREE=${PROJECT_BINARY_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
