# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.22)
project(hovcov VERSION 0.1.0 DESCRIPTION "Higher-order Voronoi coverage control" LANGUAGES CXX)

# Tests, apps and install are on when hovcov is the top-level project, off as a subproject.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(HOVCOV_TOP_LEVEL ON)
else()
  set(HOVCOV_TOP_LEVEL OFF)
endif()
option(HOVCOV_BUILD_TESTS "Build the tests" ${HOVCOV_TOP_LEVEL})
option(HOVCOV_BUILD_APPS "Build hovcov-sim" ${HOVCOV_TOP_LEVEL})
option(HOVCOV_BUILD_BENCH "Build hovcov-bench" ${HOVCOV_TOP_LEVEL})
option(HOVCOV_BUILD_EXAMPLES "Build apps/examples (run as tests)" ${HOVCOV_TOP_LEVEL})
option(HOVCOV_INSTALL "Generate the install rules and the hovcov package config" ${HOVCOV_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(HovcovCompilerSettings)
include(HovcovDependencies)
include(HovcovPython)
# The Python package (python/, tests/python): on at top level when pybind11 and a Python with
# numpy are there (scripts/install-deps.sh installs both). Off in the sanitizer builds: an
# instrumented module cannot be loaded into Debian's uninstrumented python3.
if(HOVCOV_PYTHON_FOUND AND HOVCOV_TOP_LEVEL AND NOT HOVCOV_SANITIZE AND NOT HOVCOV_FUZZ)
  set(hovcov_python_default ON)
else()
  set(hovcov_python_default OFF)
endif()
option(HOVCOV_BUILD_PYTHON "Build the Python module hovcov (python/)" ${hovcov_python_default})

# Installed programs and libraries find hovcov's shared libraries next to them, wherever the
# prefix is moved (the build tree uses CMake's absolute build RPATH).
file(RELATIVE_PATH hovcov_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${hovcov_bin_to_lib}")

# Before any add_test (apps/examples registers its examples as tests).
if(HOVCOV_BUILD_TESTS OR HOVCOV_BUILD_BENCH OR HOVCOV_BUILD_EXAMPLES)
  enable_testing()
endif()

add_subdirectory(src)
if(HOVCOV_BUILD_APPS OR HOVCOV_BUILD_EXAMPLES)
  add_subdirectory(apps)
endif()
if(HOVCOV_BUILD_TESTS OR HOVCOV_BUILD_BENCH)
  add_subdirectory(tests)
endif()
if(HOVCOV_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(docs)

if(HOVCOV_INSTALL)
  include(HovcovInstall)
endif()
