# SPDX-License-Identifier: GPL-3.0-or-later
# Same bits: the partition JSON of fixed layouts and the paper run's trajectory.csv against
# SHA-256 digests recorded before the order-k core was restructured (write_partitions.cpp).
add_executable(write_partitions write_partitions.cpp)
target_link_libraries(write_partitions PRIVATE hovcov_core hovcov_io hovcov_test_support hovcov_warnings)

set(hovcov_regression_work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME regression.same_bits_partitions
  COMMAND sh -c "rm -rf \"$2\" && mkdir -p \"$2\" && \"$1\" \"$2\" && cd \"$2\" && sha256sum --quiet --strict -c \"$3\""
          sh $<TARGET_FILE:write_partitions> ${hovcov_regression_work}/partitions
          ${CMAKE_CURRENT_SOURCE_DIR}/partitions.sha256)
if(HOVCOV_BUILD_APPS)
  add_test(NAME regression.same_bits_paper_run
    COMMAND sh -c "rm -rf \"$2\" && \"$1\" run \"$3\" --out \"$2\" --quiet && cd \"$2\" && sha256sum --quiet --strict -c \"$4\""
            sh $<TARGET_FILE:hovcov-sim> ${hovcov_regression_work}/paper
            ${PROJECT_SOURCE_DIR}/data/scenarios/paper_order2_50.yaml ${CMAKE_CURRENT_SOURCE_DIR}/paper_run.sha256)
endif()
set_tests_properties(regression.same_bits_partitions PROPERTIES LABELS regression TIMEOUT 600)
