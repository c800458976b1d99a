# SPDX-License-Identifier: GPL-3.0-or-later
# A user's project: everything it knows of hovcov comes from find_package(hovcov).
cmake_minimum_required(VERSION 3.22)
project(hovcov_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hovcov 0.1 REQUIRED COMPONENTS core io render)

# The package must come from the prefix under test, not from a build tree or elsewhere.
if(HOVCOV_EXPECTED_PREFIX)
  file(REAL_PATH ${hovcov_DIR} found_dir)
  file(REAL_PATH ${HOVCOV_EXPECTED_PREFIX} expected)
  string(FIND "${found_dir}" "${expected}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "hovcov found in ${hovcov_DIR}, not in ${HOVCOV_EXPECTED_PREFIX}")
  endif()
endif()
if(HOVCOV_EXPECTED_VERSION AND NOT hovcov_VERSION VERSION_EQUAL HOVCOV_EXPECTED_VERSION)
  message(FATAL_ERROR "hovcov_VERSION is ${hovcov_VERSION}, expected ${HOVCOV_EXPECTED_VERSION}")
endif()
foreach(t core io render)
  if(NOT TARGET hovcov::${t})
    message(FATAL_ERROR "hovcov::${t} is not defined by the package config")
  endif()
endforeach()

# Every installed header compiles on its own (self-contained, nothing missing).
get_target_property(include_dirs hovcov::core INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/hovcov/*.hpp)
if(NOT headers)
  message(FATAL_ERROR "no hovcov headers under ${include_dir}")
endif()
set(header_sources)
foreach(h ${headers})
  string(MAKE_C_IDENTIFIER ${h} id)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${h}>\n")
  list(APPEND header_sources ${source})
endforeach()
add_library(each_header_alone OBJECT ${header_sources})
target_link_libraries(each_header_alone PRIVATE hovcov::core)
# Eigen and the standard library parsed once: what matters here is that every hovcov header the
# installed ones include is installed too (run_consumer.cmake has checked that nothing else is
# included).
target_precompile_headers(each_header_alone PRIVATE <Eigen/Core> <unsupported/Eigen/AutoDiff>
  <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <memory> <optional>
  <span> <string> <string_view> <vector>)

add_executable(core_only core_only.cpp)
target_link_libraries(core_only PRIVATE hovcov::core)

add_executable(all_targets all_targets.cpp)
target_link_libraries(all_targets PRIVATE hovcov::core hovcov::io hovcov::render)
