# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -P script behind the ctest case package.find_package (see CMakeLists.txt for the -D
# arguments). Fails, naming what is wrong, unless all of this holds:
#   1. `cmake --install` of the build into WORK_DIR/prefix succeeds;
#   2. every installed header includes only the standard library, Eigen and installed hovcov
#      headers (no CGAL, Boost, oneTBB, yaml-cpp, OSMesa, src/ header);
#   3. the consumer project configures with only CMAKE_PREFIX_PATH=prefix while CGAL, TBB, Boost,
#      PNG, Freetype, yaml-cpp, nlohmann_json and PkgConfig are made unfindable, and finds hovcov
#      in the prefix; it compiles every installed header on its own and builds its programs;
#   4. the programs run and pass their checks; the core-only one does not need hovcov_io,
#      hovcov_render, yaml-cpp or OSMesa (ELF NEEDED entries); the installed hovcov-sim runs.
cmake_minimum_required(VERSION 3.22)
foreach(var HOVCOV_BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR GENERATOR HOVCOV_VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "package test: ${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# 1. Install.
set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run("cmake --install" ${CMAKE_COMMAND} --install ${HOVCOV_BUILD_DIR} --prefix ${prefix} ${config_args})
foreach(f include/hovcov/hovcov.hpp bin/hovcov-sim)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "package test: ${f} was not installed")
  endif()
endforeach()

# 2. What the installed headers include.
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
list(LENGTH headers header_count)
set(bad_includes)
foreach(h ${headers})
  file(STRINGS ${prefix}/include/${h} lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${lines})
    if(line MATCHES "#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
      set(inc ${CMAKE_MATCH_1})
      if(inc MATCHES "^hovcov/")
        if(NOT EXISTS ${prefix}/include/${inc})
          list(APPEND bad_includes "${h}: ${inc} (not installed)")
        endif()
      elseif(NOT inc MATCHES "^(Eigen/[A-Za-z]+|unsupported/Eigen/[A-Za-z]+|[a-z_]+)$")
        list(APPEND bad_includes "${h}: ${inc}")
      endif()
    endif()
  endforeach()
endforeach()
if(bad_includes)
  list(JOIN bad_includes "\n  " text)
  message(FATAL_ERROR "package test: installed headers include what a user may not have:\n  ${text}")
endif()

# 3. Configure and build the consumer against the prefix only.
set(hidden CGAL TBB Boost PNG Freetype yaml-cpp nlohmann_json PkgConfig)
set(hide_args)
foreach(p ${hidden})
  list(APPEND hide_args -DCMAKE_DISABLE_FIND_PACKAGE_${p}=ON)
endforeach()
set(build_type Release)
if(CONFIG)
  set(build_type ${CONFIG})
endif()
set(launcher_args)
if(COMPILER_LAUNCHER)
  set(launcher_args -DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER})
endif()
# A sanitizer build's libraries need the sanitizer runtime in the consumer's link too.
set(sanitize_args)
if(SANITIZE)
  set(sanitize_args -DCMAKE_CXX_FLAGS=-fsanitize=${SANITIZE} -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE})
endif()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${consumer_build}
  -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${build_type} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  ${launcher_args} ${sanitize_args} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DHOVCOV_EXPECTED_PREFIX=${prefix} -DHOVCOV_EXPECTED_VERSION=${HOVCOV_VERSION} ${hide_args})
run("building the consumer" ${CMAKE_COMMAND} --build ${consumer_build} ${config_args})

# 4. Run.
function(program_path name out)
  if(EXISTS ${consumer_build}/${name})
    set(${out} ${consumer_build}/${name} PARENT_SCOPE)
  else()
    set(${out} ${consumer_build}/${CONFIG}/${name} PARENT_SCOPE)
  endif()
endfunction()
program_path(core_only core_only_exe)
program_path(all_targets all_targets_exe)
run("running core_only" ${core_only_exe})
message(STATUS "${run_output}")
run("running all_targets" ${all_targets_exe} ${WORK_DIR}/out)
message(STATUS "${run_output}")
run("running the installed hovcov-sim" ${prefix}/bin/hovcov-sim --version)
if(NOT run_output MATCHES "${HOVCOV_VERSION}")
  message(FATAL_ERROR "package test: installed hovcov-sim --version printed '${run_output}'")
endif()

find_program(READELF readelf)
if(READELF)
  run("readelf" ${READELF} -d ${core_only_exe})
  string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed "${run_output}")
  foreach(lib hovcov_io hovcov_render yaml-cpp OSMesa)
    if(needed MATCHES "lib${lib}")
      message(FATAL_ERROR "package test: core_only needs lib${lib}:\n${needed}")
    endif()
  endforeach()
  if(NOT needed MATCHES "libhovcov_core")
    message(FATAL_ERROR "package test: core_only does not link libhovcov_core:\n${needed}")
  endif()
endif()
message(STATUS "package test: ${header_count} headers installed and compiled alone; consumer built and run")
