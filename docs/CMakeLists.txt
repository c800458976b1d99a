# SPDX-License-Identifier: GPL-3.0-or-later
# `docs`: the API reference of the public headers (HTML in <build>/docs/html), when Doxygen is
# installed. Not part of `all`; warnings, undocumented members among them, go to
# <build>/docs/doxygen-warnings.log.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(HOVCOV_DOXYGEN_INPUT "${PROJECT_SOURCE_DIR}/include/hovcov ${PROJECT_SOURCE_DIR}/docs/mainpage.md")
  set(HOVCOV_DOXYGEN_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "API reference (Doxygen) in ${CMAKE_CURRENT_BINARY_DIR}/html"
    VERBATIM)
else()
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E echo "docs: Doxygen was not found (apt-get install doxygen, then reconfigure)"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
