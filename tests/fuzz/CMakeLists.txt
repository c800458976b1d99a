# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets (issue 7). Each target's LLVMFuzzerTestOneInput is built twice:
#  - fuzz_<name>_replay, in every build: runs the committed seed corpus and the regression inputs
#    of past findings (regressions/<name>/) once each, as the ctest case fuzz.<name>.replay;
#  - fuzz_<name>, with HOVCOV_FUZZ (the sanitize preset, clang): the libFuzzer binary, run for a
#    bounded time by scripts/ci-fuzz.sh.
set(hovcov_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

function(hovcov_fuzz_target name)
  add_library(fuzz_${name}_body OBJECT fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name}_body PRIVATE hovcov_core hovcov_io hovcov_test_support
    CGAL::CGAL hovcov_warnings)

  add_executable(fuzz_${name}_replay replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE fuzz_${name}_body hovcov_io hovcov_core
    hovcov_test_support hovcov_warnings)
  # git keeps no empty folder: regressions/<name>/ exists only once a finding has been added.
  set(inputs ${hovcov_fuzz_dir}/corpus/${name})
  if(EXISTS ${hovcov_fuzz_dir}/regressions/${name})
    list(APPEND inputs ${hovcov_fuzz_dir}/regressions/${name})
  endif()
  add_test(NAME fuzz.${name}.replay COMMAND fuzz_${name}_replay ${inputs})
  set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz TIMEOUT 300)

  if(HOVCOV_FUZZ)
    add_executable(fuzz_${name} $<TARGET_OBJECTS:fuzz_${name}_body>)
    target_link_libraries(fuzz_${name} PRIVATE hovcov_io hovcov_core hovcov_test_support)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

hovcov_fuzz_target(scenario_loader)
hovcov_fuzz_target(order_k_diagram)
