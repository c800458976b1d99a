# SPDX-License-Identifier: GPL-3.0-or-later
# Finds every third-party package from the system (Debian's packages; see scripts/install-deps.sh).
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
if(HOVCOV_SANITIZE MATCHES "thread")
  # TSan needs every library that synchronises threads instrumented: the TSan-built oneTBB of
  # scripts/build-tsan-tbb.sh (Debian's source package), never the system's uninstrumented one.
  set(HOVCOV_TSAN_TBB "${PROJECT_SOURCE_DIR}/build/tsan-tbb" CACHE PATH
    "Prefix of the ThreadSanitizer-instrumented oneTBB (scripts/build-tsan-tbb.sh)")
  find_package(TBB CONFIG PATHS "${HOVCOV_TSAN_TBB}" NO_DEFAULT_PATH)
  if(NOT TBB_FOUND)
    message(FATAL_ERROR "HOVCOV_SANITIZE=thread needs a TSan-instrumented oneTBB in "
      "HOVCOV_TSAN_TBB=${HOVCOV_TSAN_TBB}: run scripts/build-tsan-tbb.sh first")
  endif()
else()
  find_package(TBB REQUIRED)
endif()
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Vector figures (PDF through Cairo) and animations (FFmpeg's libraries, in memory):
# libcairo2-dev, libavcodec-dev, libavformat-dev, libswscale-dev.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-ft)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 QUIET)
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()
if(HOVCOV_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(HOVCOV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The programs (hovcov-sim, hovcov-bench) allocate through jemalloc: a large diagram is built as
# two parts on two threads (src/voronoi/region_split.hpp), which allocate at the same time, and
# glibc's malloc made the two-thread build of 10^4 sites ~25% slower than with jemalloc (README,
# "Performance"). The library itself leaves the allocator to the program that links it, and the
# sanitizer builds keep their own (they replace malloc).
add_library(hovcov_allocator INTERFACE)
if((HOVCOV_BUILD_APPS OR HOVCOV_BUILD_BENCH) AND NOT HOVCOV_SANITIZE)
  find_library(HOVCOV_JEMALLOC_LIBRARY NAMES jemalloc REQUIRED)  # Debian's libjemalloc-dev
  # Linked even though no symbol is taken from it by name (it replaces malloc and free).
  target_link_libraries(hovcov_allocator INTERFACE
    -Wl,--push-state,--no-as-needed ${HOVCOV_JEMALLOC_LIBRARY} -Wl,--pop-state)
  target_sources(hovcov_allocator INTERFACE ${PROJECT_SOURCE_DIR}/apps/allocator/malloc_conf.cpp)
endif()
