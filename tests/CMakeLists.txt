# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Test helpers shared by the unit tests: the brute-force oracle and random configurations.
file(GLOB hovcov_test_support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(hovcov_test_support STATIC ${hovcov_test_support_sources})
target_include_directories(hovcov_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hovcov_test_support PUBLIC hovcov_core PRIVATE CGAL::CGAL hovcov_warnings)
# The sanitizer builds run the heaviest tests shorter (support/test_budget.hpp).
if(HOVCOV_SANITIZE)
  target_compile_definitions(hovcov_test_support PUBLIC HOVCOV_TEST_SANITIZED=1)
endif()

if(HOVCOV_BUILD_TESTS AND HOVCOV_SANITIZE MATCHES "thread")
  # The ThreadSanitizer build (a CI stage) runs only the tests that run threads, in one
  # executable: compiling every module's tests under TSan would cost CI minutes for nothing.
  add_executable(unit_threads
    unit/voronoi/parallel_build_test.cpp unit/voronoi/certified_vs_exact_test.cpp
    unit/voronoi/split_build_test.cpp unit/coverage/determinism_test.cpp
    unit/control/simulation_test.cpp unit/control/decentralised_test.cpp
    unit/density/raster_sequence_test.cpp)
  target_link_libraries(unit_threads PRIVATE hovcov_core hovcov_io hovcov_test_support
    GTest::gtest GTest::gtest_main CGAL::CGAL TBB::tbb hovcov_warnings)
  gtest_discover_tests(unit_threads DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threads)
elseif(HOVCOV_BUILD_TESTS)
  # One executable per module: tests/unit/<module>/*.cpp -> unit_<module>.
  file(GLOB hovcov_unit_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
  foreach(dir ${hovcov_unit_modules})
    if(IS_DIRECTORY ${dir})
      get_filename_component(module ${dir} NAME)
      file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
      if(sources)
        add_executable(unit_${module} ${sources})
        target_link_libraries(unit_${module} PRIVATE hovcov_core hovcov_test_support
          GTest::gtest GTest::gtest_main CGAL::CGAL TBB::tbb PNG::PNG hovcov_warnings)
        if(TARGET hovcov_io)
          target_link_libraries(unit_${module} PRIVATE hovcov_io)
        endif()
        if(TARGET hovcov_render)
          target_link_libraries(unit_${module} PRIVATE hovcov_render)
        endif()
        if(module STREQUAL "render")  # the animation tests decode with FFmpeg's libraries
          target_link_libraries(unit_${module} PRIVATE PkgConfig::FFMPEG)
          target_compile_definitions(unit_${module} PRIVATE HOVCOV_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
        endif()
        gtest_discover_tests(unit_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
      endif()
    endif()
  endforeach()
  if(TARGET hovcov_io)
    add_subdirectory(fuzz)
    if(NOT HOVCOV_SANITIZE)  # digests of the release build's bits (gcc, no sanitizer)
      add_subdirectory(regression)
    endif()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt AND HOVCOV_BUILD_APPS)
    add_subdirectory(cli)
  endif()
  if(HOVCOV_BUILD_PYTHON AND HOVCOV_BUILD_APPS)
    add_subdirectory(python)  # pytest against the module in the build tree
  endif()
  if(HOVCOV_INSTALL AND HOVCOV_BUILD_APPS)
    add_subdirectory(package)  # find_package(hovcov) against a temporary install
  endif()
endif()

if(HOVCOV_BUILD_BENCH)
  file(GLOB hovcov_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(hovcov_bench_sources)
    add_executable(hovcov-bench ${hovcov_bench_sources})
    target_link_libraries(hovcov-bench PRIVATE hovcov_core hovcov_test_support
      benchmark::benchmark CGAL::CGAL TBB::tbb hovcov_allocator hovcov_warnings)
    if(TARGET hovcov_io)
      target_link_libraries(hovcov-bench PRIVATE hovcov_io)  # bench_control: io::random_points_in
    endif()
    # bench_scenarios: BM_ScenarioRun/<name> for every shipped scenario.
    target_compile_definitions(hovcov-bench PRIVATE
      HOVCOV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
    if(TARGET hovcov_render)
      target_link_libraries(hovcov-bench PRIVATE hovcov_render)
    endif()
  endif()
  # Instruction-count driver for callgrind (scripts/count-instructions.sh).
  add_executable(hovcov-icount ${CMAKE_CURRENT_SOURCE_DIR}/bench/icount/hovcov_icount.cpp)
  # The allocator of hovcov-bench, whose figures these counts stand beside.
  target_link_libraries(hovcov-icount PRIVATE hovcov_core CGAL::CGAL hovcov_allocator hovcov_warnings)
endif()

# The code's shape: no function in src/ over 150 lines (Universal Ctags), no include cycle.
if(HOVCOV_BUILD_TESTS AND NOT HOVCOV_SANITIZE)
  find_program(HOVCOV_CTAGS ctags)
  find_package(Python3 COMPONENTS Interpreter)
  if(HOVCOV_CTAGS)
    add_test(NAME style.function_length COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-function-length.sh)
    set_tests_properties(style.function_length PROPERTIES LABELS style)
  endif()
  if(Python3_Interpreter_FOUND)
    add_test(NAME style.include_cycles COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-include-cycles.py)
    set_tests_properties(style.include_cycles PROPERTIES LABELS style)
  endif()
endif()
