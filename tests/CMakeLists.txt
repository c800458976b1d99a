include(GoogleTest)

# Test helpers shared by the unit tests: the brute-force oracle and random configurations.
file(GLOB hovcov_test_support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(hovcov_test_support STATIC ${hovcov_test_support_sources})
target_include_directories(hovcov_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hovcov_test_support PUBLIC hovcov_core PRIVATE CGAL::CGAL hovcov_warnings)

if(HOVCOV_BUILD_TESTS)
  # One executable per module: tests/unit/<module>/*.cpp -> unit_<module>.
  file(GLOB hovcov_unit_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
  foreach(dir ${hovcov_unit_modules})
    if(IS_DIRECTORY ${dir})
      get_filename_component(module ${dir} NAME)
      file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
      if(sources)
        add_executable(unit_${module} ${sources})
        target_link_libraries(unit_${module} PRIVATE hovcov_core hovcov_test_support
          GTest::gtest GTest::gtest_main CGAL::CGAL TBB::tbb hovcov_warnings)
        if(TARGET hovcov_io)
          target_link_libraries(unit_${module} PRIVATE hovcov_io)
        endif()
        gtest_discover_tests(unit_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
      endif()
    endif()
  endforeach()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt AND HOVCOV_BUILD_APPS)
    add_subdirectory(cli)
  endif()
endif()

if(HOVCOV_BUILD_BENCH)
  file(GLOB hovcov_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(hovcov_bench_sources)
    add_executable(hovcov-bench ${hovcov_bench_sources})
    target_link_libraries(hovcov-bench PRIVATE hovcov_core hovcov_test_support
      benchmark::benchmark CGAL::CGAL TBB::tbb hovcov_warnings)
  endif()
endif()
