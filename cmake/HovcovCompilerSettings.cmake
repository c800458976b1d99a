# SPDX-License-Identifier: GPL-3.0-or-later
# Warnings, ccache and sanitizer switches shared by every hovcov target.
find_program(HOVCOV_CCACHE ccache)
if(HOVCOV_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HOVCOV_CCACHE})
endif()

set(HOVCOV_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")
option(HOVCOV_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

add_library(hovcov_warnings INTERFACE)
target_compile_options(hovcov_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
  -Woverloaded-virtual -Wdouble-promotion -Wformat=2
  # GCC 12 reports false positives from inside CGAL and Boost.Tuple with these:
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(HOVCOV_SANITIZE)
  add_compile_options(-fsanitize=${HOVCOV_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HOVCOV_SANITIZE})
endif()
if(HOVCOV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HOVCOV_FUZZ needs clang (libFuzzer): configure with the sanitize preset")
  endif()
  # Edge-coverage feedback for libFuzzer in every target; only the fuzz targets link its main.
  # Not -fsanitize=fuzzer-no-link: its comparison tracing (trace-cmp) made the whole test suite,
  # which shares this build, ~3x slower under ASan; edge counters cost little.
  add_compile_options(-fsanitize-coverage=inline-8bit-counters,pc-table)
endif()
