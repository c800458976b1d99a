# SPDX-License-Identifier: GPL-3.0-or-later
# The Python package `hovcov`: the pybind11 module `hovcov._hovcov` (bindings/) built beside a
# copy of the pure-Python sources (hovcov/), so that ${CMAKE_CURRENT_BINARY_DIR} is an importable
# package root for the tests (tests/python) without an install. `cmake --install --component
# hovcov_python` lays out the same package with the module and hovcov's shared libraries side by
# side (RPATH $ORIGIN): the wheel's content (python/build_backend).
if(NOT HOVCOV_PYTHON_FOUND)  # cmake/HovcovPython.cmake
  message(FATAL_ERROR "HOVCOV_BUILD_PYTHON needs pybind11 (pybind11-dev) and a Python 3 with numpy "
    "(python3-dev, python3-numpy), or Python_EXECUTABLE set to one")
endif()

file(GLOB hovcov_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
# NO_EXTRAS: no LTO (a serial link of minutes on 2 cores for no measurable gain: the work is in
# hovcov_core) and no strip.
pybind11_add_module(hovcov_python MODULE NO_EXTRAS ${hovcov_python_sources})
set_target_properties(hovcov_python PROPERTIES
  OUTPUT_NAME _hovcov
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hovcov
  INSTALL_RPATH "$ORIGIN")
target_link_libraries(hovcov_python PRIVATE hovcov_core hovcov_io TBB::tbb Boost::boost yaml-cpp
  hovcov_warnings)
# pybind11 hides the module's symbols; the warnings of its headers are not ours.
target_compile_options(hovcov_python PRIVATE -Wno-shadow)

# The pure-Python part, copied next to the module on every build (copy_if_different: only edits).
file(GLOB hovcov_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hovcov/*)
add_custom_target(hovcov_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/hovcov
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${hovcov_python_files} ${CMAKE_CURRENT_BINARY_DIR}/hovcov
  COMMENT "Copying the hovcov Python sources beside the module")
add_dependencies(hovcov_python hovcov_python_files)

# EXCLUDE_FROM_ALL: only `--component hovcov_python` (the wheel) installs them, never a plain
# `cmake --install` of the C++ package.
install(TARGETS hovcov_python LIBRARY DESTINATION hovcov COMPONENT hovcov_python EXCLUDE_FROM_ALL)
install(TARGETS hovcov_core hovcov_io LIBRARY DESTINATION hovcov COMPONENT hovcov_python NAMELINK_SKIP
  EXCLUDE_FROM_ALL)
install(FILES ${hovcov_python_files} DESTINATION hovcov COMPONENT hovcov_python EXCLUDE_FROM_ALL)
