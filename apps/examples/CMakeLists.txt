# SPDX-License-Identifier: GPL-3.0-or-later
# The examples, numbered from the first use of the library to a full simulation; each is a test
# (it checks its own results against independent values and exits 1 if one is off). They need
# only hovcov::core, as a user's program linked against an installed hovcov would:
#   find_package(hovcov REQUIRED)  target_link_libraries(app PRIVATE hovcov::core)
file(GLOB hovcov_examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.cpp)
foreach(source ${hovcov_examples})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE hovcov::core hovcov_warnings)
  add_test(NAME example.${name} COMMAND example_${name})
  set_tests_properties(example.${name} PROPERTIES LABELS example TIMEOUT 120
    PASS_REGULAR_EXPRESSION "checks passed" FAIL_REGULAR_EXPRESSION "CHECK FAILED")
endforeach()
