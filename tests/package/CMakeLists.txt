# SPDX-License-Identifier: GPL-3.0-or-later
# package.find_package: installs this build into a fresh prefix and builds and runs the consumer
# project in consumer/ against it with find_package(hovcov), using only the installed files
# (run_consumer.cmake says what it checks). The consumer links the installed libraries, so the
# test compiles only the consumer's few files.
add_test(NAME package.find_package
  COMMAND ${CMAKE_COMMAND}
    -DHOVCOV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONFIG=$<CONFIG>
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DSANITIZE=${HOVCOV_SANITIZE}
    -DHOVCOV_VERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package.find_package PROPERTIES LABELS package TIMEOUT 600)
