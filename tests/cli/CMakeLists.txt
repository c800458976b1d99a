# SPDX-License-Identifier: GPL-3.0-or-later
# CLI tests: check_cli.py runs the built hovcov-sim and checks exit statuses, stderr and the
# partition and evaluate JSON's invariants. One ctest case per check (and per data scenario).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(hovcov_cli_check ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py)
set(hovcov_cli_args
  --exe $<TARGET_FILE:hovcov-sim>
  --data ${PROJECT_SOURCE_DIR}/data/scenarios
  --work ${CMAKE_CURRENT_BINARY_DIR}/work
  --version ${PROJECT_VERSION})
if(HOVCOV_SANITIZE)
  list(APPEND hovcov_cli_args --sanitized)
endif()

function(hovcov_cli_test name)
  add_test(NAME cli.${name} COMMAND Python3::Interpreter ${hovcov_cli_check} ${hovcov_cli_args} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)
endfunction()

foreach(case help version usage same_agents explicit_agents missing_scenario unwritable_json
        broken_scenario partition_png evaluate_explicit partition_density
        broken_density_cost missing_raster run_outputs run_threads run_no_overwrite run_interrupt
        broken_values run_progress unwritable_out file_size_limit full_disk
        overrides override_errors unused_keys density_zero provenance new_keys force_stale
        resume_usage kill_resume sweep figures animation
        events_run kill_resume_events events_redundancy raster_sequence)
  hovcov_cli_test(${case} ${case})
endforeach()

if(NOT HOVCOV_SANITIZE)  # the sanitizer builds keep their own malloc
  hovcov_cli_test(allocator allocator)
endif()

file(GLOB hovcov_cli_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenarios/*.yaml)
foreach(scenario ${hovcov_cli_scenarios})
  get_filename_component(file ${scenario} NAME)
  get_filename_component(stem ${scenario} NAME_WE)
  hovcov_cli_test(partition_file.${stem} partition_file ${file})
  hovcov_cli_test(run.${stem} run_scenario ${file})
  hovcov_cli_test(evaluate_file.${stem} evaluate_file ${file})
  # Writing to stdout does not depend on the scenario: the sanitizer builds check it on one
  # convex scenario and one with holes (the release build on every scenario).
  if(NOT HOVCOV_SANITIZE OR stem MATCHES "^(paper_order2_50|office_floor_order2)$")
    hovcov_cli_test(partition_stdout.${stem} partition_stdout ${file})
    hovcov_cli_test(evaluate_stdout.${stem} evaluate_stdout ${file})
  endif()
endforeach()
