# SPDX-License-Identifier: GPL-3.0-or-later
# Install rules: headers, the shared libraries hovcov::core / io / render with their exported
# targets, hovcov-sim (apps/CMakeLists.txt), and the package config that find_package(hovcov)
# reads (<prefix>/lib/cmake/hovcov).
include(CMakePackageConfigHelpers)

set(HOVCOV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hovcov CACHE STRING
  "Where the hovcov package config is installed, relative to the prefix")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hovcov DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")

set(hovcov_installed_libraries hovcov_core)
foreach(lib hovcov_io hovcov_render)
  if(TARGET ${lib})
    list(APPEND hovcov_installed_libraries ${lib})
  endif()
endforeach()
install(TARGETS ${hovcov_installed_libraries} EXPORT hovcovTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hovcovTargets NAMESPACE hovcov:: FILE hovcovTargets.cmake
  DESTINATION ${HOVCOV_INSTALL_CMAKEDIR})

# The components the config offers: core always, io and render when they were built.
set(HOVCOV_COMPONENTS core)
foreach(c io render)
  if(TARGET hovcov_${c})
    list(APPEND HOVCOV_COMPONENTS ${c})
  endif()
endforeach()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hovcovConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hovcovConfig.cmake INSTALL_DESTINATION ${HOVCOV_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hovcovConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hovcovConfig.cmake ${PROJECT_BINARY_DIR}/hovcovConfigVersion.cmake
  DESTINATION ${HOVCOV_INSTALL_CMAKEDIR})
