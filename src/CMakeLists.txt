# SPDX-License-Identifier: GPL-3.0-or-later
# hovcov::core: geometry .. control (CGAL, Eigen, Boost, TBB). Each module's .cpp files are picked
# up from its folder, so adding a file needs no edit here.
#
# The three libraries are shared: their third-party dependencies (CGAL, TBB, Boost, libpng,
# yaml-cpp, nlohmann_json, OSMesa, FreeType) are then linked into them and stay out of the
# installed package's link interface, so a program that links hovcov::core needs only Eigen's
# headers to build (a static library would hand every private dependency on to the consumer's
# link, PkgConfig::OSMESA included). DEFINE_SYMBOL "" keeps the compile lines, and so ccache,
# the same as for the static objects.
file(GLOB_RECURSE hovcov_core_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/voronoi/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/density/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cost/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/quadrature/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coverage/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cpp)
add_library(hovcov_core SHARED ${hovcov_core_sources})
add_library(hovcov::core ALIAS hovcov_core)
set_target_properties(hovcov_core PROPERTIES OUTPUT_NAME hovcov_core EXPORT_NAME core DEFINE_SYMBOL ""
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(hovcov_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# The public headers use concepts and std::span: consumers compile as C++20 at least.
target_compile_features(hovcov_core PUBLIC cxx_std_20)
# Eigen is in the public headers (Vec2); CGAL, Boost and TBB stay inside the .cpp files.
target_link_libraries(hovcov_core PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL TBB::tbb Boost::boost PNG::PNG hovcov_warnings)
target_compile_definitions(hovcov_core PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK=1)
# CGAL's arrangement iterators, under the Boolean operations that cut cells to a region with
# holes, downcast a list node to its face type, which UBSan's vptr check reports inside CGAL's
# own headers (Arrangement_2_iterators.h). The check is off for that one file and on for all
# the others.
if(HOVCOV_SANITIZE MATCHES "undefined")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/voronoi/region_cut.cpp
    PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

# hovcov::io: scenario model, YAML loader, JSON/CSV writers (+ yaml-cpp, nlohmann_json).
file(GLOB_RECURSE hovcov_io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
if(hovcov_io_sources)
  add_library(hovcov_io SHARED ${hovcov_io_sources})
  add_library(hovcov::io ALIAS hovcov_io)
  set_target_properties(hovcov_io PROPERTIES OUTPUT_NAME hovcov_io EXPORT_NAME io DEFINE_SYMBOL ""
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_link_libraries(hovcov_io PUBLIC hovcov_core
    PRIVATE yaml-cpp nlohmann_json::nlohmann_json hovcov_warnings)
endif()

# hovcov::render: figures as scenes, drawn as PNG (OSMesa, libpng, FreeType), PDF (Cairo) and SVG;
# animations encoded in memory (FFmpeg's libavcodec, libavformat, libswscale). Files are
# written through hovcov::io's whole-or-nothing output helper.
file(GLOB_RECURSE hovcov_render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
if(hovcov_render_sources AND TARGET hovcov_io)
  add_library(hovcov_render SHARED ${hovcov_render_sources})
  add_library(hovcov::render ALIAS hovcov_render)
  set_target_properties(hovcov_render PROPERTIES OUTPUT_NAME hovcov_render EXPORT_NAME render
    DEFINE_SYMBOL "" VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_link_libraries(hovcov_render PUBLIC hovcov_core
    PRIVATE hovcov_io PkgConfig::OSMESA PkgConfig::CAIRO PkgConfig::FFMPEG PNG::PNG Freetype::Freetype TBB::tbb
            hovcov_warnings)
  # The label font (fonts-dejavu-core), located now; FigureStyle::font_path overrides it.
  find_file(HOVCOV_RENDER_FONT DejaVuSans.ttf
    PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/share/fonts/TTF
          /usr/local/share/fonts /opt/homebrew/share/fonts
    DOC "TrueType font for figure labels")
  if(NOT HOVCOV_RENDER_FONT)
    message(WARNING "DejaVuSans.ttf not found (install fonts-dejavu-core or set HOVCOV_RENDER_FONT): "
      "the cost plot will fail with 'no font' unless FigureStyle::font_path is set")
    set(hovcov_render_font "")
  else()
    set(hovcov_render_font ${HOVCOV_RENDER_FONT})
  endif()
  target_compile_definitions(hovcov_render PRIVATE HOVCOV_RENDER_FONT="${hovcov_render_font}")
endif()
